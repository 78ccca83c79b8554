# server/playback: per-session playback clock, level animation, view state (SPEC §4, §5). Pure logic.
add_library(synopset_playback
  src/playback_clock.cpp
  src/level_animation.cpp
  src/playback_session.cpp
  src/selection.cpp
)
add_library(synopset::playback ALIAS synopset_playback)
target_include_directories(synopset_playback PUBLIC include PRIVATE src)
target_link_libraries(synopset_playback PUBLIC synopset::protocol)
