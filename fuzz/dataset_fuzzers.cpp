// The fuzz targets of a dataset folder (fuzz/inputs/stream_input.h), by RVIO_FUZZ_TARGET:
// 0-3 the CSVs (imu_csv, camera_csv, radar_csv, groundtruth_csv), 4-7 the YAMLs (camchain_yaml,
// imu_yaml, radar_yaml, dataset_yaml), 8 `png`.
#include <cstddef>
#include <cstdint>
#include <string>

#include "inputs/stream_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
#if RVIO_FUZZ_TARGET < 4
  rvio::fuzz::csvInput(static_cast<rvio::fuzz::CsvFile>(RVIO_FUZZ_TARGET), text);
#elif RVIO_FUZZ_TARGET < 8
  rvio::fuzz::yamlInput(static_cast<rvio::fuzz::YamlFile>(RVIO_FUZZ_TARGET - 4), text);
#else
  rvio::fuzz::pngInput(data, size);
#endif
  return 0;
}
