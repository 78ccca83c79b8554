// Video jobs over REST (issue 23 item 3) with the real renderer (llvmpipe): create, progress (REST and
// `progress` messages), the file decoded back with libavformat, cancel, the limits, expiry, shutdown.
// Deadlines are generous; nothing here asserts a speed beyond "a cancelled job stops within a second".
#include <filesystem>
#include <fstream>
#include <thread>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "server_fixture.hpp"
#include "video_decode.hpp"

using namespace synopset;
using namespace synopset::testing;
using namespace std::chrono_literals;
namespace p = synopset::protocol;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr auto kDeadline = 120s;

/// Two segments at 160x96, 10 fps: frames 0..6 played at 10 frames/s while the level goes 1 -> 2 (6
/// video frames), then frame 6 held for 0.5 s at level 4 (5 video frames): 11 frames in all.
const std::string kTour = R"({"width": 160, "height": 96, "fps": 10, "segments": [
  {"from": 0, "to": 6, "speed": 10, "level": 1, "to_level": 2},
  {"from": 6, "duration_s": 0.5, "level": 4}]})";
constexpr int kTourFrames = 11;

/// A tour long enough to be cancelled mid-way: 300 frames at 160x96.
const std::string kLongTour = R"({"width": 160, "height": 96, "fps": 30, "segments": [
  {"from": 0, "to": 300, "speed": 30, "level": 4}]})";

net::ServerConfig config_with_video_dir(const fs::path& dir) {
  net::ServerConfig c;
  c.video_dir = dir;
  return c;
}

struct VideoServer {
  TempDir videos;
  ServerFixture f{400, config_with_video_dir(videos.path())};
  VideoServer() { REQUIRE(f.dataset->wait_ready(kDeadline)); }

  HttpAnswer post(const std::string& tour, const std::string& query = "") {
    return http_request(f.port(), http::verb::post, "/api/datasets/" + f.dataset->id() + "/videos" + query,
                        tour);
  }
  /// Posts and returns the job id (the answer must be 202).
  std::string start(const std::string& tour, const std::string& query = "") {
    const auto r = post(tour, query);
    INFO(r.body);
    REQUIRE(r.status == 202);
    return json::parse(r.body).at("job").get<std::string>();
  }
  json status(const std::string& job) {
    const auto r = http_get(f.port(), "/api/videos/" + job);
    INFO(r.body);
    REQUIRE(r.status == 200);
    return json::parse(r.body);
  }
  /// Polls until the job's state is not queued or rendering.
  json wait_ended(const std::string& job) {
    const auto end = std::chrono::steady_clock::now() + kDeadline;
    json s;
    do {
      s = status(job);
      if (s.at("state") != "queued" && s.at("state") != "rendering") return s;
      std::this_thread::sleep_for(50ms);
    } while (std::chrono::steady_clock::now() < end);
    FAIL("job " << job << " still " << s.dump());
    return s;
  }
  /// Every file under the video directory.
  std::vector<fs::path> files() const {
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(videos.path()))
      if (e.is_regular_file()) out.push_back(e.path());
    return out;
  }
};

std::string error_code(const HttpAnswer& r) {
  return json::parse(r.body).at("error").at("code").get<std::string>();
}

/// The file of a finished job, written to `dir` and decoded back.
DecodedVideo download(VideoServer& s, const std::string& job, const std::string& ext,
                      const std::string& type) {
  const auto r = http_get(s.f.port(), "/api/videos/" + job + "/file");
  REQUIRE(r.status == 200);
  CHECK(r.content_type == type);
  CHECK_THAT(r.header("Content-Disposition"),
             Catch::Contains("synopset-" + s.f.dataset->id() + "-" + job + ext));
  const fs::path file = s.f.tmp.path() / ("download" + ext);
  std::ofstream(file, std::ios::binary) << r.body;
  return decode_video(file);
}

}  // namespace

TEST_CASE(
    "a video job renders the tour: progress over REST, a file that decodes with the right codec, "
    "size and frame count",
    "[net][video][gl]") {
  VideoServer s;
  const auto webm = s.start(kTour, "?format=webm");
  const json done = s.wait_ended(webm);
  INFO(done.dump());
  CHECK(done.at("state") == "done");
  CHECK(done.at("stage") == "video");
  CHECK(done.at("job") == webm);
  CHECK(done.at("done") == kTourFrames);
  CHECK(done.at("total") == kTourFrames);
  CHECK(done.at("eta_s") == 0.0);
  const auto v = download(s, webm, ".webm", "video/webm");
  CHECK(v.codec == "vp9");
  CHECK(v.width == 160);
  CHECK(v.height == 96);
  CHECK(v.frames.size() == kTourFrames);
  CHECK(v.duration_s == Approx(1.1).margin(0.05));

  // A finished job does not count against the client: the next one (MP4 by default) starts.
  const auto mp4 = s.start(kTour);
  CHECK(s.wait_ended(mp4).at("state") == "done");
  const auto m = download(s, mp4, ".mp4", "video/mp4");
  CHECK(m.codec == "h264");
  CHECK(m.width == 160);
  CHECK(m.frames.size() == kTourFrames);
}

TEST_CASE("a job started for a WebSocket client sends it progress messages up to done", "[net][video][gl]") {
  VideoServer s;
  auto c = s.f.connect();
  const auto state = c->next<p::State>(kDeadline);
  REQUIRE(state);
  const auto job = s.start(kTour, "?client=" + state->client);
  double last_done = -1;
  std::optional<p::Progress> last;
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (std::chrono::steady_clock::now() < end) {
    auto m = c->next<p::Progress>(kDeadline);
    REQUIRE(m);
    if (m->stage != p::Stage::video) continue;  // the dataset's own progress
    CHECK(m->job == job);
    CHECK(m->total == kTourFrames);
    CHECK(m->done >= last_done);
    last_done = m->done;
    last = m;
    if (m->state != "queued" && m->state != "rendering") break;
  }
  REQUIRE(last);
  CHECK(last->state == "done");
  CHECK(last->done == kTourFrames);
}

TEST_CASE("a cancelled job stops within a second and its file is removed", "[net][video][gl]") {
  VideoServer s;
  const auto job = s.start(kLongTour);
  const auto end = std::chrono::steady_clock::now() + kDeadline;
  while (s.status(job).at("done").get<int>() < 2 && std::chrono::steady_clock::now() < end)
    std::this_thread::sleep_for(20ms);
  REQUIRE(s.files().size() == 1);  // the unfinished file
  const auto r = http_request(s.f.port(), http::verb::delete_, "/api/videos/" + job);
  REQUIRE(r.status == 200);
  CHECK(json::parse(r.body).at("state") == "cancelled");
  std::this_thread::sleep_for(1s);
  const json after = s.status(job);
  CHECK(after.at("state") == "cancelled");
  CHECK(after.at("done").get<int>() < 300);
  CHECK(s.files().empty());
  std::this_thread::sleep_for(500ms);
  CHECK(s.status(job).at("done") == after.at("done"));  // no frame since
  CHECK(error_code(http_get(s.f.port(), "/api/videos/" + job + "/file")) == "not_done");
}

TEST_CASE("video limits and bad requests are refused with their codes", "[net][video][gl]") {
  VideoServer s;
  const auto refused = [&](const std::string& tour, const std::string& query = "") {
    const auto r = s.post(tour, query);
    INFO(r.body);
    return std::to_string(r.status) + " " + (r.status >= 400 ? error_code(r) : std::string());
  };
  const auto Refusal = [](int status, const char* code) { return std::to_string(status) + " " + code; };
  CHECK(
      refused(R"({"width": 1922, "height": 1080, "segments": [{"from": 0, "duration_s": 1, "level": 1}]})") ==
      Refusal(400, "video_too_large"));
  CHECK(refused(R"({"height": 1440, "segments": [{"from": 0, "duration_s": 1, "level": 1}]})") ==
        Refusal(400, "video_too_large"));
  CHECK(refused(R"({"segments": [{"from": 0, "to": 300, "speed": 0.4, "level": 1}]})") ==
        Refusal(400, "video_too_long"));
  CHECK(refused("{\"segments\": [") == Refusal(400, "bad_tour"));
  CHECK(refused(R"({"segments": [{"from": 0, "to": 401, "speed": 30, "level": 1}]})") ==
        Refusal(400, "bad_tour"));
  CHECK(refused(kTour, "?format=avi") == Refusal(400, "bad_query"));
  CHECK(refused(kTour, "?client=c999") == Refusal(400, "no_such_client"));
  CHECK(error_code(http_get(s.f.port(), "/api/videos/0123456789abcdef")) == "not_found");
  CHECK(http_get(s.f.port(), "/api/datasets/" + s.f.dataset->id() + "/videos").status == 405);
  // A page elsewhere may not start jobs (a form post needs no preflight).
  const auto foreign =
      http_request(s.f.port(), http::verb::post, "/api/datasets/" + s.f.dataset->id() + "/videos", kTour,
                   {{http::field::origin, "http://evil.example"}});
  CHECK(foreign.status == 403);
  CHECK(error_code(foreign) == "bad_origin");
  CHECK(s.files().empty());

  // One unfinished job per client, two server-wide.
  auto a = s.f.connect();
  auto b = s.f.connect();
  const auto sa = a->next<p::State>(kDeadline);
  const auto sb = b->next<p::State>(kDeadline);
  REQUIRE(sa);
  REQUIRE(sb);
  const auto first = s.start(kLongTour, "?client=" + sa->client);
  const auto again = s.post(kLongTour, "?client=" + sa->client);
  CHECK(again.status == 429);
  CHECK(error_code(again) == "job_running");
  const auto second = s.start(kLongTour);  // this address: another owner
  const auto third = s.post(kLongTour, "?client=" + sb->client);
  CHECK(third.status == 503);
  CHECK(error_code(third) == "too_many_jobs");
  CHECK_FALSE(third.header("Retry-After").empty());
  // Cancelled, the first no longer counts.
  CHECK(http_request(s.f.port(), http::verb::delete_, "/api/videos/" + first).status == 200);
  const auto fourth = s.start(kLongTour, "?client=" + sb->client);
  CHECK(http_request(s.f.port(), http::verb::delete_, "/api/videos/" + second).status == 200);
  CHECK(http_request(s.f.port(), http::verb::delete_, "/api/videos/" + fourth).status == 200);
}

TEST_CASE("finished videos are removed once their time is up, and all of them at shutdown",
          "[net][video][gl]") {
  TempDir videos;
  net::ServerConfig config = config_with_video_dir(videos.path());
  config.video_keep = 1s;
  ServerFixture f{400, config};
  REQUIRE(f.dataset->wait_ready(kDeadline));
  const auto post = [&] {
    const auto r =
        http_request(f.port(), http::verb::post, "/api/datasets/" + f.dataset->id() + "/videos", kTour);
    REQUIRE(r.status == 202);
    return json::parse(r.body).at("job").get<std::string>();
  };
  const auto count_files = [&] {
    std::size_t n = 0;
    for (const auto& e : fs::recursive_directory_iterator(videos.path())) n += e.is_regular_file();
    return n;
  };
  const auto wait_done = [&](const std::string& job) {
    const auto end = std::chrono::steady_clock::now() + kDeadline;
    while (json::parse(http_get(f.port(), "/api/videos/" + job).body).at("state") != "done")
      REQUIRE(std::chrono::steady_clock::now() < end);
  };
  const auto first = post();
  wait_done(first);
  CHECK(count_files() == 1);
  std::this_thread::sleep_for(2s);
  CHECK(http_get(f.port(), "/api/videos/" + first).status == 404);
  CHECK(count_files() == 0);

  const auto second = post();
  wait_done(second);
  CHECK(count_files() == 1);
  f.server->stop();
  CHECK(fs::is_empty(videos.path()));
}
