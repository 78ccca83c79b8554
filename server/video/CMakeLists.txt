# server/video: story videos (issue 23). Two libraries:
# - synopset_video_tour, pure (no GL, no FFmpeg): the tour JSON and its frame-by-frame schedule.
# - synopset_video: TourVideo, which renders a tour through the scene pipeline, draws captions
#   (FreeType) and encodes H.264 MP4 / VP9 WebM with FFmpeg's libraries (the only FFmpeg code).
add_library(synopset_video_tour src/tour.cpp src/schedule.cpp)
add_library(synopset::video_tour ALIAS synopset_video_tour)
target_include_directories(synopset_video_tour PUBLIC include PRIVATE src)
target_link_libraries(synopset_video_tour PUBLIC synopset::playback synopset::protocol
                                          PRIVATE nlohmann_json::nlohmann_json)

add_library(synopset_video src/video_encoder.cpp src/caption_painter.cpp src/tour_video.cpp)
add_library(synopset::video ALIAS synopset_video)
target_include_directories(synopset_video PUBLIC include PRIVATE src)
target_link_libraries(synopset_video PUBLIC synopset::video_tour synopset::scene synopset::renderer
                                     PRIVATE PkgConfig::FFMPEG PkgConfig::FREETYPE)
