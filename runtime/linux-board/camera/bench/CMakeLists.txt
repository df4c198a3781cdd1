# Host-only benchmark of the blob detector on a rendered 352 x 288 frame
# (docs/performance.md, "Robot camera: blob detection").
find_package(benchmark REQUIRED)
add_executable(bench_lb_camera bench_blob_detector.cpp)
target_link_libraries(bench_lb_camera PRIVATE tsswarm::lb_camera benchmark::benchmark)
tsswarm_warnings(bench_lb_camera)
