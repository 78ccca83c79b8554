#pragma once
// A real server on a free loopback port, serving a small generated demo dataset.
#include <functional>
#include <memory>

#include "synopset/demo/demo_writer.hpp"
#include "synopset/net/dataset_files.hpp"
#include "synopset/net/server.hpp"
#include "temp_dir.hpp"
#include "ws_client.hpp"

namespace synopset::testing {

struct ServerFixture {
  TempDir tmp;
  net::DatasetRegistry registry;
  std::unique_ptr<net::RenderService> render;
  std::unique_ptr<net::Server> server;
  std::shared_ptr<net::Dataset> dataset;

  /// `prepare` may change the dataset directory after the demo is written and before it is served;
  /// `dopt` is how the dataset is opened (its cache directory is the fixture's own).
  explicit ServerFixture(std::size_t frames = 400, net::ServerConfig config = {},
                         const std::function<void(const std::filesystem::path&)>& prepare = {},
                         net::DatasetOptions dopt = {}) {
    demo::DemoOptions o;
    o.nucleotides = 768;
    o.frames = frames;
    o.seed = 1;
    demo::write_demo(tmp.path() / "demo", o);
    if (prepare) prepare(tmp.path() / "demo");
    dopt.cache_dir = tmp.path() / "cache";
    dataset = std::make_shared<net::Dataset>(net::discover_dataset(tmp.path() / "demo"), dopt);
    registry.add(dataset);
    registry.start_all();
    render = std::make_unique<net::RenderService>();
    config.port = 0;
    server = std::make_unique<net::Server>(config, registry, *render);
    server->start();
  }
  unsigned short port() const { return server->port(); }
  std::string ws_target(const std::string& session = "") const {
    return "/ws?dataset=" + dataset->id() + (session.empty() ? "" : "&session=" + session);
  }
  /// Connects and says hello (small images keep llvmpipe quick).
  std::unique_ptr<WsClient> connect(const std::string& session = "", int width = 320, int height = 200) {
    auto c = std::make_unique<WsClient>(port(), ws_target(session));
    const protocol::ClientMessage hello = protocol::Hello{width, height, 70, std::nullopt};
    c->send(hello);
    return c;
  }
};

}  // namespace synopset::testing
