# server/net: Beast HTTP + WebSocket on one port, sessions, shared sessions, REST, metrics, datasets
# (SPEC §5). The only module that ties the scene pipeline, playback and protocol together.
# Beast lives in few translation units (beast.hpp is precompiled: each Beast TU costs ~50 s otherwise).
add_library(synopset_net
  src/http_types.cpp
  src/server_config.cpp
  src/dataset_files.cpp
  src/dataset.cpp
  src/dataset_registry.cpp
  src/palette_message.cpp
  src/metrics.cpp
  src/rest_dataset.cpp
  src/rest_compare.cpp
  src/rest_export.cpp
  src/rest_occupancy.cpp
  src/rest_pair.cpp
  src/rest_video.cpp
  src/video_jobs.cpp
  src/handle_request.cpp
  src/render_service.cpp
  src/render_job.cpp
  src/stream.cpp
  src/stream_policy.cpp
  src/stream_policy_pick.cpp
  src/stream_policy_lockstep.cpp
  src/lockstep.cpp
  src/comparisons.cpp
  src/stream_lockstep.cpp
  src/pick_job.cpp
  src/stream_updates.cpp
  src/wire_events.cpp
  src/shared_state.cpp
  src/websocket_session.cpp
  src/http_session.cpp
  src/server.cpp
)
add_library(synopset::net ALIAS synopset_net)
target_include_directories(synopset_net PUBLIC include PRIVATE src)
target_link_libraries(synopset_net
  PUBLIC synopset::trajectory synopset::analysis synopset::renderer synopset::scene synopset::playback
         synopset::protocol
         Boost::headers Threads::Threads
  PRIVATE synopset::structure synopset::video nlohmann_json::nlohmann_json spdlog::spdlog)
target_precompile_headers(synopset_net PRIVATE src/beast.hpp <nlohmann/json.hpp> <spdlog/spdlog.h>)
# Beast-free by design: compiled without the precompiled header, so that an include of Beast, asio or
# nlohmann there fails to compile here rather than hiding behind it.
set_source_files_properties(src/stream_policy.cpp src/stream_policy_pick.cpp src/pick_job.cpp src/render_job.cpp
  src/wire_events.cpp src/stream_policy_lockstep.cpp src/lockstep.cpp
  PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
