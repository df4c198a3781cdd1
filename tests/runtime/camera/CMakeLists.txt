# Tests of the robot's omnidirectional camera (runtime/linux-board/camera).
tsswarm_add_test(NAME test_lb_camera LABEL unit TIMEOUT 60
  SOURCES test_calibration.cpp test_blob_detector.cpp test_frame_sources.cpp test_board_camera.cpp
          test_calibrate_tool.cpp
  LIBS tsswarm::lb_camera)
# The detector against sim-hal's camera model on rendered scenes.
tsswarm_add_test(NAME test_lb_camera_scenes LABEL component TIMEOUT 120
  SOURCES test_sim_scenes.cpp
  LIBS tsswarm::lb_camera tsswarm::sim)
# Capture through OpenCV videoio (host builds that have it): frames written
# as a PNG sequence and an MJPG .avi, read back through OpenCvFrameSource.
if(TARGET tsswarm_lb_camera_opencv)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
  tsswarm_add_test(NAME test_lb_camera_opencv LABEL component TIMEOUT 120
    SOURCES test_opencv_source.cpp
    LIBS tsswarm::lb_camera_opencv opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_include_directories(test_lb_camera_opencv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
endif()
