# Non-visual PCL for ringcal_core, as the interface target ringcal::pcl.
#
# Debian's PCL config finds VTK for pcl_io (VTK's config needs MPI's C bindings, hence the
# MPI look-up first) and puts VTK targets on pcl_io's link interface. ringcal_core must not link
# VTK, and uses no VTK-backed PCL function, so ringcal::pcl links the PCL libraries by file with
# only their non-visual dependencies. (Debian's libpcl_io.so itself still loads VTK's IO libraries
# at run time; that is how Debian built it, not a link of ours.)
if(TARGET ringcal::pcl)
  return()
endif()
find_package(MPI COMPONENTS C QUIET)
find_package(PCL 1.10 REQUIRED COMPONENTS common io kdtree search sample_consensus filters
  registration)

add_library(ringcal_pcl INTERFACE)
add_library(ringcal::pcl ALIAS ringcal_pcl)
target_include_directories(ringcal_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
# Not segmentation: its loading alone cost every command 0.08 s (lidar/ransac_plane.h).
foreach(component common io io_ply kdtree search sample_consensus filters registration octree
    features ml)
  find_library(RINGCAL_PCL_${component} NAMES pcl_${component}
    HINTS ${PCL_LIBRARY_DIRS} NO_CACHE REQUIRED)
  target_link_libraries(ringcal_pcl INTERFACE ${RINGCAL_PCL_${component}})
endforeach()
find_package(Boost REQUIRED COMPONENTS filesystem iostreams system)
find_package(FLANN QUIET)
target_link_libraries(ringcal_pcl INTERFACE Eigen3::Eigen Boost::filesystem Boost::iostreams
  Boost::system)
if(TARGET FLANN::FLANN)
  target_link_libraries(ringcal_pcl INTERFACE FLANN::FLANN)
endif()
