// The dataset's calibration files as text (rvio/sim/stream/dataset_files.h), as a bag carries them
// on /radvio/calibration/* and `radvio ros-bridge` publishes them (latched) for radvio_node.
#pragma once

#include <functional>
#include <string>

#include "rvio/ros/bag_writer.h"
#include "rvio/sim/stream/dataset_files.h"

namespace rvio::ros1 {

/// Calls read(FILE) with `text` in a temporary FILE, so that the dataset readers check it; their
/// errors (sim::DatasetError) become a BagError naming `where` instead of FILE.
void readTextAsFile(const std::string& text, const std::string& where,
                    const std::function<void(const std::string& file)>& read);

/// The calibration from the files' text (camera and radar when their text is not empty); errors
/// name "<where>/<part>" (e.g. the topic /radvio/calibration/imu_yaml).
sim::DatasetCalibration calibrationFromText(const sim::DatasetFilesText& text,
                                            const std::string& where);

}  // namespace rvio::ros1
