// Reads a ROS 1 bag as a recording of the harness's streams, through a layout
// (rvio/ros/bag_layout.h): the same interface as sim::DatasetReader, so `radvio replay RUN.bag`
// runs the configurations on it as on a dataset folder. A bag written by BagWriter replays to the
// estimates of the dataset folder of the same run, byte for byte.
//
// Checked when constructed, each problem a BagError naming the bag, topic, field and message
// index: a mapped topic missing or of another type; a PointCloud2 without a mapped field, with a
// field that is not one number, big-endian, or with points outside its data; an image encoding
// other than mono8, bgr8, rgb8 or a size other than the calibration's; stamps of a topic not
// strictly increasing; a bag that cannot be read (truncated: `rosbag reindex` may repair it).
// Images are decoded (bgr8 and rgb8 converted to gray) when played.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rvio/ros/bag_layout.h"
#include "rvio/ros/bag_writer.h"
#include "rvio/sim/stream/dataset.h"
#include "rvio/sim/stream/message_stream.h"

namespace rvio::ros1 {

class BagReader {
 public:
  explicit BagReader(const std::string& path, const BagLayout& layout = {});
  ~BagReader();

  const sim::DatasetInfo& info() const;
  const sim::DatasetCalibration& calibration() const;
  const std::vector<sim::GroundTruthState>& groundTruth() const;
  size_t imuSamples() const;
  size_t images() const;
  size_t radarScans() const;

  /// Feeds every message to `sink` in arrival order (message_stream.h).
  void play(sim::MessageSink& sink) const;

 private:
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace rvio::ros1
