# server/video. Pure: the tour and its schedule. The encoder and captions (FFmpeg, FreeType, no GL)
# through the module's private headers; files decoded back with libavformat (video_decode).
add_executable(test_video_tour tour_test.cpp schedule_test.cpp)
target_link_libraries(test_video_tour PRIVATE synopset::video_tour synopset_test_main)
catch_discover_tests(test_video_tour PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

add_library(synopset_test_video_decode STATIC video_decode.cpp)
target_include_directories(synopset_test_video_decode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(synopset_test_video_decode PUBLIC synopset::renderer PRIVATE PkgConfig::FFMPEG)

add_executable(test_video encoder_test.cpp caption_painter_test.cpp)
target_include_directories(test_video PRIVATE ${PROJECT_SOURCE_DIR}/server/video/src)
target_link_libraries(test_video PRIVATE synopset::video synopset_test_video_decode synopset_test_main)
catch_discover_tests(test_video PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
