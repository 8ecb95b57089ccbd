# ros: ROS 1 bags in and out (docs/ros.md). Built when the ROS 1 packages are found
# (RVIO_WITH_ROS, cmake/FindROS1.cmake); nothing else of ours includes a ROS header.
rvio_library(ros PUBLIC_DEPS stream core PRIVATE_DEPS config ROS1::bag opencv_imgproc)
