// Radar files of a run folder.
//
// radar.csv: one row per detection, scans in time order, a header line first:
//   t_s,x,y,z,v_r,snr_db
//   t_s   frame start (RadarScan::t_ns) in seconds, %.9f; the Doppler refers to t_s + chirp/2
//   x,y,z position in the radar frame R (x boresight, y left, z up), m
//   v_r   radial speed, m/s, v_r = −μᵀ v_R (negative when approaching)
//   snr_db
// A scan without detections has no row. radar.yaml holds the chirp duration and everything else
// needed to read the points: the model parameters and the extrinsics q_BR, p_BR_B.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "rvio/core/messages.h"
#include "rvio/sensors/radar/radar_params.h"

namespace rvio::sensors {

inline constexpr const char* kRadarCsvHeader = "t_s,x,y,z,v_r,snr_db";

/// Writes the header line of radar.csv.
void writeRadarCsvHeader(std::ostream& out);
/// Appends the rows of one scan.
void appendRadarCsv(std::ostream& out, const RadarScan& scan);
/// Reads radar.csv back into scans (consecutive rows with the same stamp form one scan);
/// `chirp_duration_ns` is set on every scan. Throws std::runtime_error naming the file and line.
std::vector<RadarScan> readRadarCsv(const std::string& path, TimeNs chirp_duration_ns);

/// radar.yaml: the sensor name, the extrinsics (q_BR as [x, y, z, w], p_BR_B) and every model
/// parameter under `radar:` (readable by RadarParams::read).
std::string radarYaml(const std::string& name, const RadarParams& params,
                      const SensorExtrinsics& T_BR);

}  // namespace rvio::sensors
