#include "rvio/estimator/vision/feature_overlay.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace rvio::estimator::vision {
namespace {

cv::Scalar colourOf(const FeatureMarker& m) {
  if (m.is_new) return {255, 128, 0};  // blue
  switch (m.status) {
    case TrackStatus::kTracked:
      return {0, 220, 0};
    case TrackStatus::kFailedAlignment:
      return {0, 0, 255};
    case TrackStatus::kFailedTracking:
      return {0, 140, 255};
    case TrackStatus::kNotInFrame:
      break;
  }
  return {128, 128, 128};
}

void drawEllipse(cv::Mat& img, const FeatureMarker& m, const cv::Scalar& colour, double sigma) {
  const Eigen::Matrix2d cov = 0.5 * (m.pixel_covariance + m.pixel_covariance.transpose());
  if (!cov.allFinite() || cov.isZero(0.0)) return;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d ev = eig.eigenvalues().cwiseMax(0.0);
  const double a = sigma * std::sqrt(ev(1)), b = sigma * std::sqrt(ev(0));
  // skip ellipses that would cover the whole image: they hide everything else
  if (!(a < img.cols + img.rows)) return;
  const Eigen::Vector2d major = eig.eigenvectors().col(1);
  const double angle_deg = std::atan2(major.y(), major.x()) * 180.0 / M_PI;
  cv::ellipse(img,
              cv::Point2d(m.pixel.x(), m.pixel.y()),
              cv::Size2d(a, b),
              angle_deg,
              0.0,
              360.0,
              colour,
              1,
              cv::LINE_AA);
}

}  // namespace

cv::Mat drawFeatureOverlay(const cv::Mat& gray,
                           const std::vector<FeatureMarker>& markers,
                           const std::string& caption,
                           const OverlayOptions& options) {
  if (gray.empty() || gray.type() != CV_8UC1) {
    throw std::invalid_argument("drawFeatureOverlay: the image must be a non-empty CV_8UC1 matrix");
  }
  cv::Mat out;
  cv::cvtColor(gray, out, cv::COLOR_GRAY2BGR);
  const int r = options.marker_radius_px;
  for (const FeatureMarker& m : markers) {
    if (m.status == TrackStatus::kNotInFrame && !m.is_new) continue;
    if (!m.pixel.allFinite() || m.pixel.x() < 0 || m.pixel.y() < 0 || m.pixel.x() > out.cols - 1 ||
        m.pixel.y() > out.rows - 1) {
      continue;
    }
    const cv::Scalar colour = colourOf(m);
    const cv::Point centre(static_cast<int>(std::lround(m.pixel.x())),
                           static_cast<int>(std::lround(m.pixel.y())));
    if (m.is_new) {
      cv::rectangle(out, centre - cv::Point(r, r), centre + cv::Point(r, r), colour, 1);
    } else {
      cv::circle(out, centre, r, colour, 1, cv::LINE_AA);
    }
    cv::circle(out, centre, 1, colour, cv::FILLED);
    if (options.draw_ellipses) drawEllipse(out, m, colour, options.ellipse_sigma);
    if (options.draw_ids && m.id >= 0) {
      cv::putText(out,
                  std::to_string(m.id),
                  centre + cv::Point(r + 2, -r),
                  cv::FONT_HERSHEY_PLAIN,
                  0.8,
                  colour,
                  1,
                  cv::LINE_AA);
    }
  }
  if (!caption.empty()) {
    cv::putText(out, caption, {6, 16}, cv::FONT_HERSHEY_PLAIN, 1.0, {0, 0, 0}, 3, cv::LINE_AA);
    cv::putText(
        out, caption, {6, 16}, cv::FONT_HERSHEY_PLAIN, 1.0, {255, 255, 255}, 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace rvio::estimator::vision
