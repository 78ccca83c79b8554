# server/analysis: base pairing, design, status, SynopBond table, events, unwrapping, smoothing (SPEC §3).
# Pure code: no GL, Beast or JSON.
add_library(synopset_analysis
  src/model.cpp
  src/hb_mesh.cpp
  src/hb_energy.cpp
  src/pair_finder.cpp
  src/unwrap.cpp
  src/design.cpp
  src/status.cpp
  src/occupancy.cpp
  src/occupancy_store.cpp
  src/bond_cache.cpp
  src/synopbond_table.cpp
  src/synopbond_rows.cpp
  src/events.cpp
  src/comparison.cpp
  src/display.cpp
  src/smoothed_trajectory.cpp
)
add_library(synopset::analysis ALIAS synopset_analysis)
target_include_directories(synopset_analysis PUBLIC include PRIVATE src)
target_link_libraries(synopset_analysis PUBLIC synopset::trajectory glm::glm Threads::Threads)
