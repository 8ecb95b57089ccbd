# The estimator: Eigen, OpenCV (imgproc/features2d) and yaml-cpp for its configuration.
# It must never link MuJoCo, OSMesa, sim, scenes or sensors.
rvio_library(estimator
  PUBLIC_DEPS Eigen3::Eigen opencv_core opencv_imgproc opencv_features2d yaml-cpp)
target_include_directories(estimator PUBLIC ${OpenCV_INCLUDE_DIRS})
