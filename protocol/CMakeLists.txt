# protocol: typed WebSocket messages and the binary frame header (SPEC §5). A leaf: nlohmann-json only.
add_library(synopset_protocol
  src/client_messages.cpp
  src/server_messages.cpp
  src/frame_header.cpp
)
add_library(synopset::protocol ALIAS synopset_protocol)
target_include_directories(synopset_protocol PUBLIC include PRIVATE src)
target_link_libraries(synopset_protocol PRIVATE nlohmann_json::nlohmann_json)
# The fixtures (one JSON file per message) are read by the C++ tests and the web client's tests.
set(SYNOPSET_PROTOCOL_FIXTURES "${CMAKE_CURRENT_SOURCE_DIR}/fixtures" CACHE INTERNAL "protocol fixtures")
