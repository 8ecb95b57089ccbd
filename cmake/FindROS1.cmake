# FindROS1: the ROS 1 C++ libraries Debian 12 ships (librosbag-dev, libroscpp-dev, the message
# packages; tools/setup installs them). ROS 1 is not found through CMake configs here: Debian gives
# pkg-config files for some parts and none for pluginlib/class_loader, whose headers the rosbag
# headers include. This module finds the headers and libraries directly.
#
# Defines ROS1_FOUND and two imported targets:
#   ROS1::bag   read and write bags (rosbag_storage) and the message types we use: sensor_msgs,
#               nav_msgs, geometry_msgs, std_msgs, tf2_msgs (header-only)
#   ROS1::node  ROS1::bag plus a node's libraries (roscpp, rosgraph_msgs for /clock)
include(FindPackageHandleStandardArgs)

find_path(ROS1_INCLUDE_DIR rosbag/bag.h)
find_path(ROS1_MSGS_INCLUDE_DIR sensor_msgs/PointCloud2.h)
# pluginlib and friends are ROS 2's header layout: <pluginlib>/pluginlib/x.hpp
set(ROS1_EXTRA_INCLUDE_DIRS "")
foreach(part pluginlib class_loader rcpputils rcutils ament_index_cpp)
  find_path(ROS1_${part}_DIR ${part} PATH_SUFFIXES ${part} PATHS /usr/include/${part} NO_DEFAULT_PATH)
  if(ROS1_${part}_DIR)
    list(APPEND ROS1_EXTRA_INCLUDE_DIRS ${ROS1_${part}_DIR})
  endif()
endforeach()

set(ROS1_BAG_LIBRARY_NAMES rosbag_storage roslz4 roscpp_serialization rostime cpp_common
                           console_bridge boost_filesystem)
set(ROS1_NODE_LIBRARY_NAMES roscpp rosconsole xmlrpcpp boost_system)
set(ROS1_LIBRARY_VARS "")
foreach(name ${ROS1_BAG_LIBRARY_NAMES} ${ROS1_NODE_LIBRARY_NAMES})
  find_library(ROS1_${name}_LIBRARY ${name})
  list(APPEND ROS1_LIBRARY_VARS ROS1_${name}_LIBRARY)
endforeach()

find_package_handle_standard_args(ROS1
  REQUIRED_VARS ROS1_INCLUDE_DIR ROS1_MSGS_INCLUDE_DIR ROS1_pluginlib_DIR ROS1_class_loader_DIR
                ${ROS1_LIBRARY_VARS})

if(ROS1_FOUND AND NOT TARGET ROS1::bag)
  add_library(ROS1::bag INTERFACE IMPORTED)
  # SYSTEM: the ROS headers' own warnings are not ours
  set_target_properties(ROS1::bag PROPERTIES
    INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${ROS1_INCLUDE_DIR};${ROS1_EXTRA_INCLUDE_DIRS}"
    INTERFACE_INCLUDE_DIRECTORIES "${ROS1_INCLUDE_DIR};${ROS1_EXTRA_INCLUDE_DIRS}")
  foreach(name ${ROS1_BAG_LIBRARY_NAMES})
    target_link_libraries(ROS1::bag INTERFACE ${ROS1_${name}_LIBRARY})
  endforeach()
  add_library(ROS1::node INTERFACE IMPORTED)
  target_link_libraries(ROS1::node INTERFACE ROS1::bag)
  foreach(name ${ROS1_NODE_LIBRARY_NAMES})
    target_link_libraries(ROS1::node INTERFACE ${ROS1_${name}_LIBRARY})
  endforeach()
endif()
mark_as_advanced(ROS1_INCLUDE_DIR ROS1_MSGS_INCLUDE_DIR ${ROS1_LIBRARY_VARS})
