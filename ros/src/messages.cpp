#include "rvio/ros/messages.h"

#include <cmath>
#include <cstring>
#include <opencv2/imgproc.hpp>

#include "bag_messages.h"

namespace rvio::ros1 {
namespace {

// The offset of a named point field holding one number, with its reader.
struct FieldReader {
  uint32_t offset = 0;
  uint8_t datatype = 0;

  double read(const uint8_t* point) const {
    switch (datatype) {
      case sensor_msgs::PointField::INT8: return get<int8_t>(point);
      case sensor_msgs::PointField::UINT8: return get<uint8_t>(point);
      case sensor_msgs::PointField::INT16: return get<int16_t>(point);
      case sensor_msgs::PointField::UINT16: return get<uint16_t>(point);
      case sensor_msgs::PointField::INT32: return get<int32_t>(point);
      case sensor_msgs::PointField::UINT32: return get<uint32_t>(point);
      case sensor_msgs::PointField::FLOAT32: return get<float>(point);
      default: return get<double>(point);
    }
  }
  template <typename T>
  double get(const uint8_t* point) const {
    T v;
    std::memcpy(&v, point + offset, sizeof(T));
    return static_cast<double>(v);
  }
};

size_t fieldSize(uint8_t datatype) {
  switch (datatype) {
    case sensor_msgs::PointField::INT8:
    case sensor_msgs::PointField::UINT8: return 1;
    case sensor_msgs::PointField::INT16:
    case sensor_msgs::PointField::UINT16: return 2;
    case sensor_msgs::PointField::INT32:
    case sensor_msgs::PointField::UINT32:
    case sensor_msgs::PointField::FLOAT32: return 4;
    case sensor_msgs::PointField::FLOAT64: return 8;
    default: return 0;
  }
}

FieldReader findField(const sensor_msgs::PointCloud2& cloud, const std::string& name,
                      const std::string& role) {
  std::string names;
  for (const sensor_msgs::PointField& f : cloud.fields) {
    names += (names.empty() ? "" : " ") + f.name;
    if (f.name != name) continue;
    const size_t size = fieldSize(f.datatype);
    if (size == 0 || f.count != 1) {
      throw MessageError("field '" + name + "' is not one number (datatype " +
                         std::to_string(f.datatype) + ", count " + std::to_string(f.count) + ")");
    }
    if (f.offset + size > cloud.point_step) {
      throw MessageError("field '" + name + "' at offset " + std::to_string(f.offset) +
                         " lies outside the point (point_step " +
                         std::to_string(cloud.point_step) + ")");
    }
    return {f.offset, f.datatype};
  }
  throw MessageError("PointCloud2 has no field '" + name + "' (the " + role +
                     "; set radar_fields: in --bag-config); its fields: " +
                     (names.empty() ? "none" : names));
}

}  // namespace

ros::Time rosTime(TimeNs t_ns) {
  if (t_ns < 0) throw MessageError("negative timestamp " + std::to_string(t_ns) + " ns");
  ros::Time t;
  t.fromNSec(static_cast<uint64_t>(t_ns));
  return t;
}

sensor_msgs::Imu imuMessage(const ImuSample& m, const std::string& frame,
                            const sim::ImuCalibration& imu) {
  sensor_msgs::Imu msg;
  msg.header.stamp = rosTime(m.t_ns);
  msg.header.frame_id = frame;
  msg.orientation_covariance[0] = -1.0;  // sensor_msgs/Imu: no orientation estimate
  msg.angular_velocity = toVector3(m.gyr_B);
  msg.linear_acceleration = toVector3(m.acc_B);
  // discrete-time variances of the white noise: density² · rate
  const double var_g = imu.gyroscope_noise_density * imu.gyroscope_noise_density * imu.rate_hz;
  const double var_a =
      imu.accelerometer_noise_density * imu.accelerometer_noise_density * imu.rate_hz;
  for (int i = 0; i < 3; ++i) {
    msg.angular_velocity_covariance[4 * i] = var_g;
    msg.linear_acceleration_covariance[4 * i] = var_a;
  }
  return msg;
}

sensor_msgs::Image imageMessage(const Image& m, const std::string& frame) {
  sensor_msgs::Image img;
  img.header.stamp = rosTime(m.t_ns);
  img.header.frame_id = frame;
  img.height = static_cast<uint32_t>(m.gray.rows);
  img.width = static_cast<uint32_t>(m.gray.cols);
  img.encoding = "mono8";
  img.is_bigendian = 0;
  img.step = img.width;
  img.data.resize(static_cast<size_t>(img.step) * img.height);
  for (int r = 0; r < m.gray.rows; ++r) {
    std::memcpy(img.data.data() + static_cast<size_t>(r) * img.step, m.gray.ptr<uint8_t>(r),
                img.width);
  }
  return img;
}

sensor_msgs::CameraInfo cameraInfoMessage(const PinholeIntrinsics& k,
                                          const sensor_msgs::Image& image) {
  sensor_msgs::CameraInfo info;
  info.header = image.header;
  info.width = static_cast<uint32_t>(k.width);
  info.height = static_cast<uint32_t>(k.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

sensor_msgs::PointCloud2 cloudMessage(const RadarScan& m, const RadarFields& f,
                                      const std::string& frame) {
  sensor_msgs::PointCloud2 cloud;
  cloud.header.stamp = rosTime(m.t_ns);
  cloud.header.frame_id = frame;
  cloud.height = 1;
  cloud.width = static_cast<uint32_t>(m.points.size());
  std::vector<std::string> names = {f.x, f.y, f.z, f.doppler};
  if (!f.snr.empty()) names.push_back(f.snr);
  for (size_t i = 0; i < names.size(); ++i) {
    sensor_msgs::PointField field;
    field.name = names[i];
    field.offset = static_cast<uint32_t>(8 * i);
    field.datatype = sensor_msgs::PointField::FLOAT64;
    field.count = 1;
    cloud.fields.push_back(field);
  }
  cloud.is_bigendian = false;
  cloud.point_step = static_cast<uint32_t>(8 * names.size());
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(static_cast<size_t>(cloud.row_step));
  uint8_t* out = cloud.data.data();
  for (const RadarPoint& p : m.points) {
    const double v[5] = {p.p_R.x(), p.p_R.y(), p.p_R.z(), f.doppler_sign * p.v_r, p.snr_db};
    std::memcpy(out, v, cloud.point_step);
    out += cloud.point_step;
  }
  return cloud;
}

ImuSample imuSample(const sensor_msgs::Imu& m) {
  ImuSample s;
  s.t_ns = nanoseconds(m.header.stamp);
  s.gyr_B = fromVector3(m.angular_velocity);
  s.acc_B = fromVector3(m.linear_acceleration);
  if (!s.gyr_B.allFinite() || !s.acc_B.allFinite()) throw MessageError("a value is not finite");
  return s;
}

RadarScan radarScan(const sensor_msgs::PointCloud2& cloud, const RadarFields& names,
                    TimeNs chirp_ns) {
  const FieldReader x = findField(cloud, names.x, "x coordinate");
  const FieldReader y = findField(cloud, names.y, "y coordinate");
  const FieldReader z = findField(cloud, names.z, "z coordinate");
  const FieldReader v = findField(cloud, names.doppler, "Doppler speed");
  FieldReader snr;
  if (!names.snr.empty()) snr = findField(cloud, names.snr, "SNR");
  if (cloud.is_bigendian) throw MessageError("big-endian points");
  const size_t points = static_cast<size_t>(cloud.width) * cloud.height;
  if (cloud.height > 0 && (cloud.row_step < static_cast<size_t>(cloud.width) * cloud.point_step ||
                           cloud.data.size() < static_cast<size_t>(cloud.row_step) * cloud.height)) {
    throw MessageError(std::to_string(points) + " points of " + std::to_string(cloud.point_step) +
                       " bytes do not fit its data (" + std::to_string(cloud.data.size()) +
                       " bytes, row_step " + std::to_string(cloud.row_step) + ")");
  }
  RadarScan scan;
  scan.t_ns = nanoseconds(cloud.header.stamp);
  scan.chirp_duration_ns = chirp_ns;
  scan.points.reserve(points);
  for (uint32_t r = 0; r < cloud.height; ++r) {
    for (uint32_t c = 0; c < cloud.width; ++c) {
      const uint8_t* p = cloud.data.data() + static_cast<size_t>(r) * cloud.row_step +
                         static_cast<size_t>(c) * cloud.point_step;
      RadarPoint point;
      point.p_R = {x.read(p), y.read(p), z.read(p)};
      point.v_r = names.doppler_sign * v.read(p);
      if (!names.snr.empty()) point.snr_db = snr.read(p);
      if (!point.p_R.allFinite() || !std::isfinite(point.v_r)) continue;  // no detection
      scan.points.push_back(point);
    }
  }
  return scan;
}

void checkImage(const sensor_msgs::Image& img, const PinholeIntrinsics& k) {
  size_t channels = 0;
  if (img.encoding == "mono8") channels = 1;
  else if (img.encoding == "bgr8" || img.encoding == "rgb8") channels = 3;
  else throw MessageError("image encoding '" + img.encoding + "' (allowed: mono8, bgr8, rgb8)");
  if (static_cast<int>(img.width) != k.width || static_cast<int>(img.height) != k.height) {
    throw MessageError("image is " + std::to_string(img.width) + "x" + std::to_string(img.height) +
                       ", the camera calibration says " + std::to_string(k.width) + "x" +
                       std::to_string(k.height));
  }
  if (img.step < img.width * channels ||
      img.data.size() < static_cast<size_t>(img.step) * img.height) {
    throw MessageError("image data (" + std::to_string(img.data.size()) + " bytes, step " +
                       std::to_string(img.step) + ") is smaller than its size");
  }
}

cv::Mat grayImage(const sensor_msgs::Image& img) {
  const int type = img.encoding == "mono8" ? CV_8UC1 : CV_8UC3;
  const cv::Mat view(static_cast<int>(img.height), static_cast<int>(img.width), type,
                     const_cast<uint8_t*>(img.data.data()), img.step);
  cv::Mat gray;
  if (img.encoding == "mono8") gray = view.clone();
  else cv::cvtColor(view, gray, img.encoding == "bgr8" ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  return gray;
}

}  // namespace rvio::ros1
