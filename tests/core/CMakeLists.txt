find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
ringcal_test(ringcal_core_tests core
  SOURCES
    bad_input_test.cpp
    dataset_test.cpp
    exports_test.cpp
    files_test.cpp
    image_io_test.cpp
    intrinsics_io_test.cpp
    result_io_test.cpp
    rigid3_test.cpp
    rotation_test.cpp
    scan_io_test.cpp
  LIBS ringcal_core opencv_imgcodecs)
