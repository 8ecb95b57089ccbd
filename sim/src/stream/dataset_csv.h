// CSV and YAML pieces of the dataset folder (private to dataset_*.cpp).
#pragma once

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "rvio/sim/stream/dataset.h"

namespace rvio::sim::dataset {

inline constexpr const char* kImuHeader =
    "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
    "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]";
inline constexpr const char* kCamHeader = "#timestamp [ns],filename";
inline constexpr const char* kRadarHeader =
    "#timestamp [ns],x [m],y [m],z [m],v_r [m s^-1],snr [dB]";
inline constexpr const char* kGroundTruthHeader =
    "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],"
    "q_RS_z [],v_RS_R_x [m s^-1],v_RS_R_y [m s^-1],v_RS_R_z [m s^-1],b_w_RS_S_x [rad s^-1],"
    "b_w_RS_S_y [rad s^-1],b_w_RS_S_z [rad s^-1],b_a_RS_S_x [m s^-2],b_a_RS_S_y [m s^-2],"
    "b_a_RS_S_z [m s^-2]";

/// "%.17g": reads back to the same double.
std::string exact(double x);

/// One data row of a CSV file: its fields and where it is.
struct CsvRow {
  int line = 0;
  std::vector<std::string> fields;
};

/// Reads `dir/relative`: a first line starting with '#' (the header), then rows of exactly
/// `columns` comma-separated fields. Throws DatasetError "relative:line: ..." on a missing file
/// (or a directory, a device, one over kDatasetCsvFile's size), a missing header, an empty row or
/// a wrong field count.
std::vector<CsvRow> readCsv(const std::string& dir, const std::string& relative, size_t columns);
/// The same for the text of a CSV file; `relative` names it in messages.
std::vector<CsvRow> parseCsv(const std::string& text, const std::string& relative, size_t columns);

/// The rows of each CSV file as messages, checked (stamps increasing, finite numbers, unit
/// quaternions); throw DatasetError naming the file and line.
inline constexpr const char* kImuCsv = "imu0/data.csv";
inline constexpr const char* kCamCsv = "cam0/data.csv";
inline constexpr const char* kRadarCsv = "radar0/data.csv";
inline constexpr const char* kTruthCsv = "state_groundtruth_estimate0/data.csv";
std::vector<ImuSample> imuFromCsv(const std::vector<CsvRow>& rows);
std::vector<GroundTruthState> truthFromCsv(const std::vector<CsvRow>& rows);
std::vector<RadarScan> radarFromCsv(const std::vector<CsvRow>& rows, TimeNs chirp_ns);
/// cam0/data.csv: a stamp and a file name inside cam0/data/ per row.
struct ImageRow {
  TimeNs t_ns = 0;
  std::string name;
  int line = 0;
};
std::vector<ImageRow> imagesFromCsv(const std::vector<CsvRow>& rows);

/// Field parsers; throw DatasetError "file:line: column 'name' ..." on anything but a finite number.
TimeNs parseStamp(const std::string& file, const CsvRow& row, size_t column);
double parseDouble(const std::string& file, const CsvRow& row, size_t column, const char* name);

/// Throws DatasetError unless `t_ns` is strictly later than `previous_ns` (unsorted or duplicate).
void checkIncreasing(const std::string& file, const CsvRow& row, TimeNs t_ns, TimeNs previous_ns);

[[noreturn]] void fail(const std::string& file, int line, const std::string& what);

/// Calibration files (Kalibr style) and dataset.yaml.
std::string camchainYaml(const PinholeIntrinsics& k, const SensorExtrinsics& T_BC);
std::string imuYaml(const ImuCalibration& imu);
std::string infoYaml(const DatasetInfo& info);
void readCamchain(const std::string& path, PinholeIntrinsics& k, SensorExtrinsics& T_BC);
void readImuYaml(const std::string& path, ImuCalibration& imu);
void readRadarYaml(const std::string& path, sensors::RadarParams& params, SensorExtrinsics& T_BR);
void readInfoYaml(const std::string& path, DatasetInfo& info);
/// The same from the text of each file; `label` names it in messages.
void parseCamchain(const std::string& text,
                   const std::string& label,
                   PinholeIntrinsics& k,
                   SensorExtrinsics& T_BC);
void parseImuYaml(const std::string& text, const std::string& label, ImuCalibration& imu);
void parseRadarYaml(const std::string& text,
                    const std::string& label,
                    sensors::RadarParams& params,
                    SensorExtrinsics& T_BR);
void parseInfoYaml(const std::string& text, const std::string& label, DatasetInfo& info);

/// Width and height from a PNG's IHDR; throws DatasetError (naming `where`) unless the file is an
/// 8-bit grayscale PNG (a regular file within kImageFile's size).
void pngSize(const std::string& path, const std::string& where, int& width, int& height);

}  // namespace rvio::sim::dataset
