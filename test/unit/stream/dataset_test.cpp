// Dataset folders: round trip of every file type (bit-exact numbers, images, calibration), replay
// order, and a clear error naming file and line for each kind of bad dataset.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include <libdeflate.h>

#include "../../sim/src/stream/gray_png_decoder.h"  // private; its row filters tested directly
#include "../../sim/src/stream/gray_png_encoder.h"  // private; the recorder's PNG writer
#include "rvio/sim/stream/dataset.h"
#include "support/dataset_fixture.h"

namespace rvio::sim {
namespace {

namespace fs = std::filesystem;
using test_support::calibration;
using test_support::writeSmallDataset;

struct Collector : MessageSink {
  std::vector<ImuSample> imu;
  std::vector<Image> images;
  std::vector<RadarScan> scans;
  std::string order;
  void onImu(const ImuSample& m) override { imu.push_back(m); order += 'i'; }
  void onImage(const Image& m) override { images.push_back(m); order += 'c'; }
  void onRadar(const RadarScan& m) override { scans.push_back(m); order += 'r'; }
};

std::string freshDir(const std::string& name) {
  const std::string dir = std::string(RVIO_TEST_TMP_DIR) + "/dataset_test/" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(Dataset, RoundTripIsBitExact) {
  const std::string dir = freshDir("roundtrip");
  std::vector<ImuSample> imu;
  writeSmallDataset(dir, &imu);
  const DatasetReader reader(dir);
  EXPECT_EQ(reader.info().name, "small");
  EXPECT_EQ(reader.info().seed, 7u);
  EXPECT_EQ(reader.info().drift_variant, "return_to_start");
  EXPECT_EQ(*reader.info().length_m, 1.0 / 3.0);
  EXPECT_EQ(reader.info().estimator.radar_rotation_prior_error_deg,
            Eigen::Vector3d(1.0 / 3, -80.0, 1e-3));  // bit for bit
  EXPECT_EQ(reader.info().faults.drop_probability[2], 1.0 / 3);
  ASSERT_TRUE(reader.info().faults.camera_blackout);
  EXPECT_EQ(reader.info().faults.camera_blackout->end_s, 2.0);
  EXPECT_FALSE(reader.info().faults.radar_outage);
  const DatasetCalibration c = calibration(), r = reader.calibration();
  EXPECT_EQ(r.camera->width, 16);
  EXPECT_EQ(r.camera->fx, 8.25);
  EXPECT_EQ(r.camera->cy, 5.5);
  EXPECT_LT((r.T_BC.p_BS_B - c.T_BC.p_BS_B).norm(), 1e-15);
  EXPECT_LT(r.T_BC.q_BS.angularDistance(c.T_BC.q_BS), 1e-12);
  EXPECT_LT(r.T_BR.q_BS.angularDistance(c.T_BR.q_BS), 1e-12);
  EXPECT_EQ(r.T_BR.p_BS_B, c.T_BR.p_BS_B);
  EXPECT_EQ(r.radar->chirp_duration_ms, 20.0);
  EXPECT_EQ(r.imu.gyroscope_noise_density, 1.25e-4);
  ASSERT_EQ(reader.groundTruth().size(), 21u);
  EXPECT_EQ(reader.groundTruth()[3].p_IB_I.y(), 1.0 / 3);
  EXPECT_EQ(reader.groundTruth()[3].b_a.x(), 1e-3);

  Collector got;
  reader.play(got);
  ASSERT_EQ(got.imu.size(), imu.size());
  for (size_t i = 0; i < imu.size(); ++i) {
    EXPECT_EQ(got.imu[i].t_ns, imu[i].t_ns);
    EXPECT_EQ(got.imu[i].acc_B, imu[i].acc_B);  // bit for bit
    EXPECT_EQ(got.imu[i].gyr_B, imu[i].gyr_B);
  }
  ASSERT_EQ(got.images.size(), 3u);
  EXPECT_EQ(got.images[1].gray.at<uint8_t>(1, 2), static_cast<uint8_t>(18 * 7 + 10));
  ASSERT_EQ(got.scans.size(), 5u);
  EXPECT_TRUE(got.scans[1].points.empty());  // the empty scan survives
  EXPECT_EQ(got.scans[0].points[1].v_r, -std::sqrt(3.0));
  EXPECT_EQ(got.scans[0].midChirpNs(), 10'000'000);
  // arrival order: image and radar after the IMU sample of the same time
  EXPECT_EQ(got.order.substr(0, 6), "iciiri");
}

// Copies the good dataset, applies `mutate`, and expects a DatasetError whose message matches.
void expectError(const std::string& name, const std::function<void(const std::string&)>& mutate,
                 const std::string& pattern) {
  const std::string dir = freshDir(name);
  writeSmallDataset(dir);
  mutate(dir);
  try {
    const DatasetReader reader(dir);
    Collector sink;
    reader.play(sink);
    ADD_FAILURE() << name << ": no error";
  } catch (const DatasetError& e) {
    EXPECT_TRUE(std::regex_search(e.what(), std::regex(pattern))) << name << ": " << e.what();
  }
}

void replaceLine(const std::string& path, int line_no, const std::string& text) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  lines.at(line_no - 1) = text;
  std::ofstream out(path);
  for (const auto& l : lines) out << l << "\n";
}

std::string lineOf(const std::string& path, int line_no) {
  std::ifstream in(path);
  std::string l;
  for (int i = 0; i < line_no; ++i) std::getline(in, l);
  return l;
}

TEST(Dataset, MissingFolderAndFiles) {
  EXPECT_THROW(DatasetReader("/nonexistent/dataset"), DatasetError);
  expectError("no_imu", [](const std::string& d) { fs::remove(d + "/imu0/data.csv"); },
              "imu0/data.csv: missing");
  expectError("no_camchain", [](const std::string& d) { fs::remove(d + "/cam0/camchain.yaml"); },
              "cam0/camchain.yaml: missing");
  expectError(
      "no_png",
      [](const std::string& d) { fs::remove(d + "/cam0/data/50000000.png"); },
      "cam0/data.csv:3: image .*50000000.png does not exist");
  expectError("no_cam_csv", [](const std::string& d) { fs::remove(d + "/cam0/data.csv"); },
              "cam0/data.csv: missing");
  expectError("no_radar_yaml", [](const std::string& d) { fs::remove(d + "/radar0/radar.yaml"); },
              "radar0/radar.yaml: missing");
  expectError("no_imu_yaml", [](const std::string& d) { fs::remove(d + "/imu0/imu.yaml"); },
              "imu0/imu.yaml: missing");
}

TEST(Dataset, UnsortedAndDuplicateStamps) {
  expectError("imu_dup", [](const std::string& d) {
    const std::string f = d + "/imu0/data.csv";
    replaceLine(f, 4, lineOf(f, 3));
  }, "imu0/data.csv:4: duplicate timestamp 5000000");
  expectError("imu_unsorted", [](const std::string& d) {
    const std::string f = d + "/imu0/data.csv";
    const std::string a = lineOf(f, 5), b = lineOf(f, 6);
    replaceLine(f, 5, b);
    replaceLine(f, 6, a);
  }, "imu0/data.csv:6: .*earlier .*sorted");
  expectError("radar_unsorted", [](const std::string& d) {
    replaceLine(d + "/radar0/data.csv", 2, "30000000,1,0,0,0,10");
  }, "radar0/data.csv:3: .*earlier");
  expectError("cam_dup", [](const std::string& d) {
    replaceLine(d + "/cam0/data.csv", 3, "0,50000000.png");
  }, "cam0/data.csv:3: duplicate");
  expectError("cam_unsorted", [](const std::string& d) {
    const std::string f = d + "/cam0/data.csv";
    const std::string a = lineOf(f, 3), b = lineOf(f, 4);
    replaceLine(f, 3, b);
    replaceLine(f, 4, a);
  }, "cam0/data.csv:4: .*earlier .*sorted");
  expectError("truth_dup", [](const std::string& d) {
    const std::string f = d + "/state_groundtruth_estimate0/data.csv";
    replaceLine(f, 5, lineOf(f, 4));
  }, "state_groundtruth_estimate0/data.csv:5: duplicate timestamp");
}

TEST(Dataset, MalformedRows) {
  expectError("imu_text", [](const std::string& d) {
    replaceLine(d + "/imu0/data.csv", 3, "5000000,1,2,x,4,5,6");
  }, "imu0/data.csv:3: column 'w_z': 'x' is not a finite number");
  expectError("imu_fields", [](const std::string& d) {
    replaceLine(d + "/imu0/data.csv", 7, "25000000,1,2,3");
  }, "imu0/data.csv:7: expected 7 comma-separated fields, got 4");
  expectError("imu_stamp", [](const std::string& d) {
    replaceLine(d + "/imu0/data.csv", 2, "0.5,1,2,3,4,5,6");
  }, "imu0/data.csv:2: timestamp '0.5' is not a non-negative integer");
  expectError("gt_nan", [](const std::string& d) {
    const std::string f = d + "/state_groundtruth_estimate0/data.csv";
    std::string l = lineOf(f, 2);
    replaceLine(f, 2, l.substr(0, l.find(',')) + ",nan" + l.substr(l.find(',', l.find(',') + 1)));
  }, "state_groundtruth_estimate0/data.csv:2: .*not a finite number");
  expectError("no_header", [](const std::string& d) {
    replaceLine(d + "/radar0/data.csv", 1, "1,2,3,4,5,6");
  }, "radar0/data.csv:1: expected a header");
  expectError("empty_row", [](const std::string& d) { replaceLine(d + "/cam0/data.csv", 2, ""); },
              "cam0/data.csv:2: empty row");
  expectError("radar_mixed_empty", [](const std::string& d) {
    std::ofstream(d + "/radar0/data.csv", std::ios::app) << "90000000,,,,,\n90000000,1,0,0,0,9\n";
  }, "radar0/data.csv:\\d+: a scan without points");
}

// Each file of the layout read bounded (rvio/core/file_read.h): a directory or a device in its
// place is named, never read without end.
TEST(Dataset, FilesThatAreNotFilesAreNamed) {
  const auto replace_by_dir = [](const std::string& file) {
    return [file](const std::string& d) {
      fs::remove(d + "/" + file);
      fs::create_directory(d + "/" + file);
    };
  };
  const auto replace_by_zero = [](const std::string& file) {
    return [file](const std::string& d) {
      fs::remove(d + "/" + file);
      fs::create_symlink("/dev/zero", d + "/" + file);
    };
  };
  expectError("imu_csv_dir",
              replace_by_dir("imu0/data.csv"),
              "^imu0/data.csv: is a directory, not a file \\(");
  expectError("radar_csv_zero",
              replace_by_zero("radar0/data.csv"),
              "^radar0/data.csv: is not a regular file \\(a device, FIFO or socket\\)");
  expectError("info_zero",
              replace_by_zero("dataset.yaml"),
              "dataset.yaml: is not a regular file \\(a device, FIFO or socket\\)$");
  expectError("camchain_dir",
              replace_by_dir("cam0/camchain.yaml"),
              "cam0/camchain.yaml: is a directory, not a file$");
  expectError("png_dir",
              replace_by_dir("cam0/data/0.png"),
              "^cam0/data.csv:2: image .*0.png is a directory, not a file$");
}

TEST(Dataset, ResolutionOutOfRangeIsAnErrorNotAConversion) {
  int case_no = 0;
  for (const char* resolution : {"[1e300, 12]", "[16, 40000]", "[16.5, 12]", "[0, 12]"}) {
    expectError(
        "resolution_" + std::to_string(case_no++),
        [resolution](const std::string& d) {
          std::ifstream in(d + "/cam0/camchain.yaml");
          std::string text((std::istreambuf_iterator<char>(in)), {});
          text = std::regex_replace(text,
                                    std::regex("resolution: \\[16, 12\\]"),
                                    std::string("resolution: ") + resolution);
          std::ofstream(d + "/cam0/camchain.yaml") << text;
        },
        "'cam0.resolution' expected \\[width, height\\] in whole pixels, each in "
        "\\[1, 32768\\]");
  }
}

TEST(Dataset, BadImages) {
  expectError("wrong_size", [](const std::string& d) {
    cv::imwrite(d + "/cam0/data/50000000.png", cv::Mat(10, 16, CV_8UC1, cv::Scalar(3)));
  }, "cam0/data.csv:3: image 50000000.png is 16x10, cam0/camchain.yaml says 16x12");
  expectError("colour", [](const std::string& d) {
    cv::imwrite(d + "/cam0/data/0.png", cv::Mat(12, 16, CV_8UC3, cv::Scalar(3, 4, 5)));
  }, "cam0/data.csv:2: image .*0.png must be 8-bit grayscale");
  expectError("not_png", [](const std::string& d) {
    std::ofstream(d + "/cam0/data/0.png") << "this is not an image at all, just text";
  }, "cam0/data.csv:2: image .*0.png is not a PNG");
  expectError("truncated_png", [](const std::string& d) {
    const std::string f = d + "/cam0/data/100000000.png";
    fs::resize_file(f, 40);
  }, "cam0/data.csv:4: image .*100000000.png cannot be decoded");
  expectError("escaping_name", [](const std::string& d) {
    replaceLine(d + "/cam0/data.csv", 2, "0,../../imu0/data.csv");
  }, "cam0/data.csv:2: filename");
}

// Replay decodes the common PNGs itself (libdeflate); the pixels must be OpenCV's, bit for bit, for
// every filter and compression an encoder may choose: noise (adaptive filters pick each type) plus
// a gradient and flat areas.
TEST(Dataset, ImagesDecodeExactlyAsOpenCvReadsThem) {
  const std::string dir = freshDir("png_settings");
  writeSmallDataset(dir);
  cv::RNG rng(5);
  const std::vector<std::vector<int>> settings = {
      {},
      {cv::IMWRITE_PNG_COMPRESSION, 0},
      {cv::IMWRITE_PNG_COMPRESSION, 9},
      {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_FILTERED},
      {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY},
      {cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_FIXED}};
  for (size_t k = 0; k < settings.size(); ++k) {
    std::vector<cv::Mat> written;
    for (const char* name : {"0.png", "50000000.png", "100000000.png"}) {
      cv::Mat m(12, 16, CV_8UC1);
      rng.fill(m, cv::RNG::UNIFORM, 0, 256);
      for (int y = 0; y < 12; ++y) {
        for (int x = 0; x < 16; ++x) {
          if (y < 4) m.at<uint8_t>(y, x) = static_cast<uint8_t>(16 * x + y);  // gradient
          if (x > 12) m.at<uint8_t>(y, x) = 200;                              // flat
        }
      }
      ASSERT_TRUE(cv::imwrite(dir + "/cam0/data/" + name, m, settings[k]));
      written.push_back(cv::imread(dir + "/cam0/data/" + name, cv::IMREAD_UNCHANGED));
    }
    const DatasetReader reader(dir);
    Collector got;
    reader.play(got);
    ASSERT_EQ(got.images.size(), 3u);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(got.images[i].gray.type(), CV_8UC1);
      EXPECT_EQ(cv::norm(got.images[i].gray, written[i], cv::NORM_INF), 0.0)
          << "setting " << k << ", image " << i;
    }
  }
}

namespace {

void appendBe32(std::vector<uint8_t>& out, uint32_t v) {
  for (int s = 24; s >= 0; s -= 8) out.push_back(static_cast<uint8_t>(v >> s));
}

void appendChunk(std::vector<uint8_t>& out, const char* type, const std::vector<uint8_t>& data) {
  appendBe32(out, static_cast<uint32_t>(data.size()));
  const size_t at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  appendBe32(out, libdeflate_crc32(0, out.data() + at, data.size() + 4));
}

/// An 8-bit grayscale PNG whose every row carries the filter type `filter` (PNG spec §9.2),
/// built by hand: encoders choose their filters themselves.
std::vector<uint8_t> grayPngWithFilter(const cv::Mat& image, uint8_t filter) {
  std::vector<uint8_t> raw;
  for (int y = 0; y < image.rows; ++y) {
    raw.push_back(filter);
    for (int x = 0; x < image.cols; ++x) {
      const int left = x ? image.at<uint8_t>(y, x - 1) : 0;
      raw.push_back(static_cast<uint8_t>(image.at<uint8_t>(y, x) - (filter == 1 ? left : 0)));
    }
  }
  libdeflate_compressor* c = libdeflate_alloc_compressor(6);
  std::vector<uint8_t> z(libdeflate_zlib_compress_bound(c, raw.size()));
  z.resize(libdeflate_zlib_compress(c, raw.data(), raw.size(), z.data(), z.size()));
  libdeflate_free_compressor(c);
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  appendBe32(ihdr, image.cols);
  appendBe32(ihdr, image.rows);
  ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0});
  appendChunk(png, "IHDR", ihdr);
  appendChunk(png, "IDAT", z);
  appendChunk(png, "IEND", {});
  return png;
}

}  // namespace

// The Sub filter's running sum is undone 16 bytes at a time plus a scalar tail: rows shorter than,
// equal to and longer than one block, and not a multiple of it, must decode to the pixels.
TEST(Dataset, SubFilteredRowsOfEveryWidthDecodeExactly) {
  cv::RNG rng(11);
  rvio::sim::dataset::GrayPngDecoder decoder;
  for (int width : {1, 7, 15, 16, 17, 31, 32, 33, 720, 723}) {
    cv::Mat image(5, width, CV_8UC1);
    rng.fill(image, cv::RNG::UNIFORM, 0, 256);
    for (uint8_t filter : {0, 1}) {
      SCOPED_TRACE("width " + std::to_string(width) + ", filter " + std::to_string(filter));
      const std::vector<uint8_t> png = grayPngWithFilter(image, filter);
      std::string why;
      const cv::Mat got = decoder.decode(png.data(), png.size(), why);
      ASSERT_FALSE(got.empty()) << why;
      EXPECT_EQ(cv::norm(got, image, cv::NORM_INF), 0.0);
      const cv::Mat opencv = cv::imdecode(png, cv::IMREAD_UNCHANGED);
      EXPECT_EQ(cv::norm(opencv, image, cv::NORM_INF), 0.0);
    }
  }  // a file larger than the reader's first buffer (64 kB) is read whole
  cv::Mat noise(300, 400, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  const std::string path = freshDir("png_large") + "/noise.png";
  ASSERT_TRUE(cv::imwrite(path, noise));
  ASSERT_GT(std::filesystem::file_size(path), 100'000u);
  std::string why;
  const cv::Mat got = decoder.read(path, why);
  ASSERT_FALSE(got.empty()) << why;
  EXPECT_EQ(cv::norm(got, noise, cv::NORM_INF), 0.0);
}

// The recorder's PNGs at every kind of level: OpenCV (libpng, an independent decoder) and replay's
// decoder both read back the pixels. Level 0 is the raw image in stored deflate blocks with every
// row unfiltered: its size is exact, and each row's filter byte 0 and pixels appear verbatim.
TEST(Dataset, RecorderPngsReadBackExactlyAtEveryLevel) {
  cv::RNG rng(13);
  dataset::GrayPngDecoder decoder;
  for (int level : {0, 1, 6, 12}) {
    dataset::GrayPngEncoder encoder(level);
    for (cv::Size size : {cv::Size(1, 1), cv::Size(17, 5), cv::Size(723, 541)}) {
      cv::Mat image(size, CV_8UC1);
      rng.fill(image, cv::RNG::UNIFORM, 0, 256);
      image.rowRange(0, (size.height + 1) / 2).setTo(77);  // flat half: compressible
      const std::vector<uint8_t> png = encoder.encode(image);
      const cv::Mat opencv = cv::imdecode(png, cv::IMREAD_UNCHANGED);
      ASSERT_EQ(opencv.type(), CV_8UC1) << "level " << level;
      EXPECT_EQ(cv::norm(opencv, image, cv::NORM_INF), 0.0) << "level " << level << " " << size;
      std::string why;
      const cv::Mat ours = decoder.decode(png.data(), png.size(), why);
      ASSERT_FALSE(ours.empty()) << why;
      EXPECT_EQ(cv::norm(ours, image, cv::NORM_INF), 0.0) << "level " << level << " " << size;
      const size_t raw = static_cast<size_t>(size.height) * (size.width + 1);
      const size_t blocks = (raw + 65534) / 65535;  // a stored block holds at most 65535 bytes
      if (level == 0) {
        // signature 8, IHDR 25, IDAT 12 + zlib header 2 + 5 per block + raw + Adler-32 4, IEND 12
        EXPECT_EQ(png.size(), 8 + 25 + 12 + 2 + 5 * blocks + raw + 4 + 12) << size;
        const uint8_t* first_row = png.data() + 8 + 25 + 8 + 2 + 5;
        EXPECT_EQ(first_row[0], 0) << "filter type None";
        EXPECT_EQ(std::memcmp(first_row + 1, image.ptr<uint8_t>(0), size.width), 0);
      } else if (size.width > 100) {
        EXPECT_LT(png.size(), raw * 3 / 4) << "level " << level << " compresses";
      }
    }
  }
  dataset::GrayPngEncoder encoder(0);
  EXPECT_THROW(encoder.encode(cv::Mat(4, 4, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(encoder.encode(cv::Mat()), std::invalid_argument);
}

TEST(Dataset, RecordedAtAnyLevelTheDatasetReplaysTheSamePixels) {
  for (int level : {0, 9}) {
    const std::string dir = freshDir("level_" + std::to_string(level));
    DatasetWriter w(dir, DatasetInfo{}, calibration(), level);
    Image img;
    img.t_ns = 0;
    img.gray = cv::Mat(12, 16, CV_8UC1);
    cv::RNG(level).fill(img.gray, cv::RNG::UNIFORM, 0, 256);
    w.onImu(ImuSample{});
    w.onImage(img);
    w.finish();
    const DatasetReader reader(dir);
    Collector got;
    reader.play(got);
    ASSERT_EQ(got.images.size(), 1u);
    EXPECT_EQ(cv::norm(got.images[0].gray, img.gray, cv::NORM_INF), 0.0) << "level " << level;
  }
}

TEST(Dataset, AnUnknownPngCompressionLevelIsAnError) {
  for (int level : {-1, 13}) {
    try {
      DatasetWriter w(freshDir("bad_level"), DatasetInfo{}, calibration(), level);
      ADD_FAILURE() << "level " << level << " accepted";
    } catch (const DatasetError& e) {
      EXPECT_TRUE(std::regex_search(
          e.what(), std::regex("bad_level: PNG compression level " + std::to_string(level) +
                               " is not allowed \\(0 = uncompressed.*12 = smallest\\)")))
          << e.what();
    }
  }
  EXPECT_THROW(dataset::GrayPngEncoder(13), std::invalid_argument);
}

TEST(Dataset, CorruptImageDataIsAnError) {
  expectError("bad_crc", [](const std::string& d) {
    const std::string f = d + "/cam0/data/50000000.png";
    std::fstream io(f, std::ios::in | std::ios::out | std::ios::binary);
    io.seekp(45);  // inside the first IDAT chunk (after signature 8 + IHDR 25 + IDAT header 8)
    io.put('\x5a');
  }, "cam0/data.csv:3: image .*50000000.png cannot be decoded: corrupt chunk");
}

TEST(Dataset, BadRecordedPriorOrFaultsAreAnError) {
  expectError("prior_too_large", [](const std::string& d) {
    std::ofstream(d + "/dataset.yaml")
        << "name: x\nestimator: {radar_rotation_prior_error_deg: [0, 190, 0]}\n";
  }, "dataset.yaml:2:.*radar_rotation_prior_error_deg.*norm below 180");
  expectError("prior_unknown_key", [](const std::string& d) {
    std::ofstream(d + "/dataset.yaml") << "estimator: {radar_rotation_prior_deg: [0, 1, 0]}\n";
  }, "dataset.yaml:1:.*radar_rotation_prior_deg");
  expectError("bad_fault", [](const std::string& d) {
    std::ofstream(d + "/dataset.yaml") << "faults: {drop: {radar: 1.5}}\n";
  }, "dataset.yaml:1:.*radar");
}

TEST(Dataset, MissingCalibrationKeys) {
  expectError("no_intrinsics", [](const std::string& d) {
    test_support::removeLinesContaining(d + "/cam0/camchain.yaml", "intrinsics");
  }, "cam0/camchain.yaml:\\d+:\\d+: 'cam0.intrinsics' is required");
  expectError("no_noise", [](const std::string& d) {
    test_support::removeLinesContaining(d + "/imu0/imu.yaml", "gyroscope_noise_density");
  }, "imu0/imu.yaml.*gyroscope_noise_density.*required");
  expectError("no_radar_extrinsics", [](const std::string& d) {
    test_support::removeLinesContaining(d + "/radar0/radar.yaml", "p_BR_B");
  }, "radar0/radar.yaml.*p_BR_B.*required");
}

TEST(Dataset, RadarNoiseIsReadBackOrNotStated) {
  const std::string dir = freshDir("radar_noise");
  writeSmallDataset(dir);
  EXPECT_EQ(DatasetReader(dir).calibration().radar->doppler_noise_std_mps,
            calibration().radar->doppler_noise_std_mps);
  test_support::removeLinesContaining(dir + "/radar0/radar.yaml", "doppler_noise_std_mps");
  EXPECT_FALSE(DatasetReader(dir).calibration().radar->doppler_noise_std_mps);  // real data
}

}  // namespace
}  // namespace rvio::sim
