add_library(synopset_trajectory
  src/parse_error.cpp
  src/topology.cpp
  src/frame_parser.cpp
  src/frame_scan.cpp
  src/frame_index.cpp
  src/index_extend.cpp
  src/trajectory_store.cpp
  src/zstd_frames.cpp
  src/several_frames.cpp
)
add_library(synopset::trajectory ALIAS synopset_trajectory)
target_include_directories(synopset_trajectory PUBLIC include PRIVATE src)
target_link_libraries(synopset_trajectory PUBLIC synopset::parallel glm::glm Threads::Threads)
target_link_libraries(synopset_trajectory PRIVATE PkgConfig::ZSTD)
