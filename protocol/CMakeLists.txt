# protocol: typed WebSocket messages and the binary frame header (SPEC §5). A leaf: nlohmann-json only.
add_library(synopset_protocol
  src/client_messages.cpp
  src/server_messages.cpp
  src/frame_header.cpp
)
add_library(synopset::protocol ALIAS synopset_protocol)

# The message bounds live in one place, fixtures/other/limits.json: the C++ constants are generated from
# it here (a changed file re-runs CMake), the server serves the same values at /api/limits, and the
# page applies them at start.
set(limits_file "${CMAKE_CURRENT_SOURCE_DIR}/fixtures/other/limits.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${limits_file}")
file(READ "${limits_file}" limits_json)
foreach(key max_image_side max_image_pixels max_connections max_sessions max_message_bytes
            max_queued_messages max_request_body_bytes max_request_header_bytes)
  string(JSON LIMIT_${key} GET "${limits_json}" ${key})
endforeach()
foreach(key max_waiting_images max_images_per_connection)
  string(JSON LIMIT_render_queue_${key} GET "${limits_json}" render_queue ${key})
endforeach()
foreach(key max_width max_height max_duration_s max_jobs max_jobs_per_connection keep_files_s)
  string(JSON LIMIT_video_${key} GET "${limits_json}" video ${key})
endforeach()
foreach(key min_datasets max_datasets max_name_length)
  string(JSON LIMIT_compare_${key} GET "${limits_json}" compare ${key})
endforeach()
foreach(key max_items max_ranges)
  string(JSON LIMIT_selection_${key} GET "${limits_json}" selection ${key})
endforeach()
set(limits_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
configure_file(limits.hpp.in "${limits_dir}/synopset/protocol/limits.hpp" @ONLY)

target_include_directories(synopset_protocol PUBLIC include "${limits_dir}" PRIVATE src)
target_link_libraries(synopset_protocol PRIVATE nlohmann_json::nlohmann_json)
# The fixtures (one JSON file per message) are read by the C++ tests and the web client's tests.
set(SYNOPSET_PROTOCOL_FIXTURES "${CMAKE_CURRENT_SOURCE_DIR}/fixtures" CACHE INTERNAL "protocol fixtures")
