// A recorded run on disk in the field's conventions (EuRoC/ASL layout, Kalibr-style YAML), written
// by `radvio record` and read by `radvio replay` (and by anyone with a recording of their own).
//
//   DATASET/
//     dataset.yaml                       name, seed, drift_variant, length_m, duration_s (optional)
//     imu0/data.csv                      #timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],
//                                        w_RS_S_z [rad s^-1],a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],
//                                        a_RS_S_z [m s^-2]
//     imu0/imu.yaml                      Kalibr imu.yaml: noise densities, random walks, update_rate
//     cam0/data.csv                      #timestamp [ns],filename        (stamp = mid-exposure)
//     cam0/data/<timestamp>.png          8-bit grayscale, the size camchain.yaml states
//     cam0/camchain.yaml                 Kalibr camchain: pinhole intrinsics [fu, fv, pu, pv],
//                                        resolution, T_cam_imu (4x4, p_C = T_cam_imu p_B)
//     radar0/data.csv                    #timestamp [ns],x [m],y [m],z [m],v_r [m s^-1],snr [dB]
//                                        one row per point, the points of a scan share its stamp
//                                        (frame start); a scan without points is one row with
//                                        empty fields ("<stamp>,,,,,") so that replay sees it
//     radar0/radar.yaml                  sensors::radarYaml: extrinsics q_BR_xyzw, p_BR_B and the
//                                        model parameters (chirp_duration_ms, ...)
//     state_groundtruth_estimate0/data.csv   #timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],
//                                        p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],
//                                        v_RS_R_x [m s^-1],v_RS_R_y,v_RS_R_z,b_w_RS_S_x [rad s^-1],
//                                        b_w_RS_S_y,b_w_RS_S_z,b_a_RS_S_x [m s^-2],b_a_RS_S_y,
//                                        b_a_RS_S_z            (R = I, S = B; optional)
//
// imu0 is required; cam0, radar0 and the ground truth are optional (a folder that is there must be
// complete). Numbers are written with 17 significant digits, so a replay reads back the very
// doubles the live run produced. Every problem of a dataset is a DatasetError naming the file and
// line. Docs: docs/datasets.md.
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/sensors/radar/radar_params.h"
#include "rvio/sim/stream/estimator_settings.h"
#include "rvio/sim/stream/faults.h"
#include "rvio/sim/stream/message_stream.h"

namespace rvio::sim {

class DatasetError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Kalibr's IMU noise model (continuous-time densities).
struct ImuCalibration {
  double rate_hz = 200.0;
  double accelerometer_noise_density = 1.4e-3;  ///< m/s²/√Hz
  double accelerometer_random_walk = 8.5e-5;    ///< m/s³/√Hz
  double gyroscope_noise_density = 5.5e-5;      ///< rad/s/√Hz
  double gyroscope_random_walk = 1.7e-6;        ///< rad/s²/√Hz
};

struct DatasetCalibration {
  ImuCalibration imu;
  std::optional<PinholeIntrinsics> camera;  ///< with cam0
  SensorExtrinsics T_BC;
  std::optional<sensors::RadarParams> radar;  ///< with radar0
  SensorExtrinsics T_BR;
};

/// What the run knew beyond the sensors (dataset.yaml); all optional for foreign datasets.
struct DatasetInfo {
  std::string name = "dataset";   ///< the run folder's name on replay
  uint64_t seed = 0;
  std::string drift_variant = "final";  ///< or "return_to_start"
  std::optional<double> length_m, duration_s;
  /// The recorded scenario's `estimator:` section (the radar rotation prior error its live run
  /// gave the estimators; dataset.yaml `estimator: {radar_rotation_prior_error_deg: [x, y, z]}`).
  /// Replay starts from it, so it gives the live run's estimates; the command line replaces it.
  /// Zero when absent (real data: the calibration files are the prior).
  EstimatorSettings estimator;
  /// The recorded scenario's `faults:` section. The folder holds the undamaged stream (a dataset
  /// has sorted, unique stamps); replay applies the faults to it as the live run did, with the
  /// recorded seed, unless told not to (`radvio replay --no-faults`).
  FaultSettings faults;
};

/// One row of state_groundtruth_estimate0/data.csv.
struct GroundTruthState {
  TimeNs t_ns = 0;
  Eigen::Vector3d p_IB_I = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_IB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_I = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_g = Eigen::Vector3d::Zero();
  Eigen::Vector3d b_a = Eigen::Vector3d::Zero();
};

/// Writes a dataset while the stream passes through it. The folder is created; one that already
/// holds a dataset's files (imu0/, cam0/, ..., dataset.yaml) is refused, never overwritten
/// (`radvio record` claims an empty folder first, docs/run-folders.md). Throws DatasetError naming
/// a path that cannot be written.
///
/// Images are 8-bit grayscale PNGs. `png_compression_level` 0 (the default) stores the pixels
/// uncompressed inside the PNG: the folder is ~1.6x larger (noisy rendered frames barely
/// compress) but replay decodes a frame by a copy instead of inflating it. Levels 1-12
/// (libdeflate's; 12 smallest) give the smaller folder. Any level is a standard PNG.
class DatasetWriter : public MessageSink {
 public:
  static constexpr int kDefaultPngCompressionLevel = 0;
  static constexpr int kMaxPngCompressionLevel = 12;

  /// Throws DatasetError for a compression level outside 0..kMaxPngCompressionLevel.
  DatasetWriter(const std::string& dir, const DatasetInfo& info,
                const DatasetCalibration& calibration,
                int png_compression_level = kDefaultPngCompressionLevel);
  ~DatasetWriter() override;

  void onImu(const ImuSample& sample) override;
  void onImage(const Image& image) override;
  void onRadar(const RadarScan& scan) override;
  void addGroundTruth(const GroundTruthState& state);
  /// Flushes and closes every file (also done by the destructor, which cannot report errors).
  void finish();
  /// Bytes written so far (CSV rows, PNGs, YAML).
  uint64_t bytesWritten() const;

 private:
  struct Files;
  std::unique_ptr<Files> files_;
};

/// Rewrites DIR/dataset.yaml (e.g. with the length and duration known after the flight).
void writeDatasetInfo(const std::string& dir, const DatasetInfo& info);

/// Reads and checks a whole dataset when constructed (CSV rows, stamps, calibration keys, the
/// header of every PNG); images are decoded when played.
class DatasetReader {
 public:
  explicit DatasetReader(const std::string& dir);
  ~DatasetReader();

  const DatasetInfo& info() const;
  const DatasetCalibration& calibration() const;
  const std::vector<GroundTruthState>& groundTruth() const;
  size_t imuSamples() const;
  size_t images() const;
  size_t radarScans() const;

  /// Feeds every message to `sink` in arrival order (message_stream.h). Throws DatasetError if a
  /// PNG cannot be decoded or has the wrong size (naming cam0/data.csv and its line).
  void play(MessageSink& sink) const;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace rvio::sim
