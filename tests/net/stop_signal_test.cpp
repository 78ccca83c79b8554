// A stop signal that comes the moment the server answers stops it cleanly instead of killing the
// process (serve's SIGTERM test failed now and then: the signal set was made only after start()).
#include <signal.h>

#include <catch2/catch.hpp>

#include "synopset/net/server.hpp"

using namespace synopset::net;

TEST_CASE("a SIGTERM right after start is caught and run_until_signal returns it", "[net][serve]") {
  DatasetRegistry registry;
  RenderService render;
  ServerConfig config;
  config.port = 0;
  Server server(config, registry, render);
  server.catch_signals();
  server.start();
  REQUIRE(server.port() != 0);
  REQUIRE(raise(SIGTERM) == 0);  // before anyone waits: it must be kept, not end the process
  CHECK(server.run_until_signal() == SIGTERM);
}
