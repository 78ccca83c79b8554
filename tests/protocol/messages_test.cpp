#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "fixture_io.hpp"
#include "synopset/protocol/messages.hpp"

using namespace synopset::protocol;
using nlohmann::json;

namespace {
const std::set<std::string> kServerTypes = {"state",   "synopbond", "progress", "events",
                                            "palette", "error",     "counts",   "picked"};
}  // namespace

TEST_CASE("every fixture parses and serialises back to itself", "[protocol]") {
  int client = 0, server = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SYNOPSET_PROTOCOL_FIXTURES)) {
    if (entry.path().extension() != ".json") continue;
    const std::string name = entry.path().stem().string();
    INFO(name);
    const std::string text = read_fixture(entry.path().filename().string());
    const json expected = json::parse(text);
    REQUIRE(expected.at("type") == name);
    if (kServerTypes.count(name)) {
      auto r = parse_server_message(text);
      INFO(r.error.message);
      REQUIRE(r);
      CHECK(type_name(*r.message) == name);
      CHECK(json::parse(to_json(*r.message)) == expected);
      ++server;
    } else {
      auto r = parse_client_message(text);
      INFO(r.error.message);
      REQUIRE(r);
      CHECK(type_name(*r.message) == name);
      CHECK(json::parse(to_json(*r.message)) == expected);
      ++client;
    }
  }
  // One fixture per message type.
  CHECK(client == static_cast<int>(std::variant_size_v<ClientMessage>));
  CHECK(server == static_cast<int>(std::variant_size_v<ServerMessage>));
}

TEST_CASE("fixtures carry the values of their files", "[protocol]") {
  auto hello = parse_client_message(read_fixture("hello.json"));
  REQUIRE(hello);
  const auto& h = std::get<Hello>(*hello.message);
  CHECK(h.width == 1280);
  CHECK(h.height == 720);
  CHECK(h.quality == 80);
  CHECK(h.palette == ColourPalette::cvd);
  auto level = parse_client_message(read_fixture("level.json"));
  REQUIRE(level);
  CHECK(std::get<Level>(*level.message).target == 4.0);
  CHECK(std::get<Level>(*level.message).easing == Easing::smooth);
  auto play = parse_client_message(read_fixture("play.json"));
  REQUIRE(play);
  CHECK(std::get<Play>(*play.message).between_events);
  auto plain_play = parse_client_message(R"({"type":"play"})");
  REQUIRE(plain_play);
  CHECK_FALSE(std::get<Play>(*plain_play.message).between_events);
  CHECK(to_json(*plain_play.message) == R"({"type":"play"})");
  CHECK(parse_client_message(R"({"type":"play","between_events":1})").error.code == "bad_message");
  auto sb = parse_server_message(read_fixture("synopbond.json"));
  REQUIRE(sb);
  const auto& s = std::get<SynopBond>(*sb.message);
  CHECK(s.frame_ranges.size() == 2);
  CHECK(s.frame_ranges[1] == std::pair<std::int64_t, std::int64_t>{5, 10});
  CHECK(s.bonded[1][1] == Approx(0.25));
  auto st = parse_server_message(read_fixture("state.json"));
  REQUIRE(st);
  const auto& state = std::get<State>(*st.message);
  CHECK(state.frames == 2000);
  CHECK(state.frames_estimated == 370000);
  CHECK(state.indexing);
  CHECK(state.pending_seek == 30000);
  // No seek waiting: null on the wire, nullopt here.
  json none = json::parse(read_fixture("state.json"));
  none["pending_seek"] = nullptr;
  auto st2 = parse_server_message(none.dump());
  REQUIRE(st2);
  CHECK_FALSE(std::get<State>(*st2.message).pending_seek);
  CHECK(json::parse(to_json(*st2.message)).at("pending_seek").is_null());
}

TEST_CASE("hello.palette is optional, palette messages carry every colour as #rrggbb", "[protocol]") {
  auto plain = parse_client_message(R"({"type":"hello","width":64,"height":64,"quality":50})");
  REQUIRE(plain);
  CHECK_FALSE(std::get<Hello>(*plain.message).palette);
  CHECK(json::parse(to_json(*plain.message)).count("palette") == 0);
  auto standard = parse_client_message(R"({"type":"hello","width":64,"height":64,"palette":"default"})");
  REQUIRE(standard);
  CHECK(std::get<Hello>(*standard.message).palette == ColourPalette::standard);
  CHECK(parse_client_message(R"({"type":"hello","width":64,"height":64,"palette":"CVD"})").error.code ==
        "bad_message");
  CHECK_FALSE(parse_client_message(R"({"type":"hello","width":64,"height":64,"palette":1})"));

  auto p = parse_server_message(read_fixture("palette.json"));
  REQUIRE(p);
  const auto& pal = std::get<Palette>(*p.message);
  CHECK(pal.name == ColourPalette::cvd);
  CHECK(pal.status.at("incorrect") == "#d55e00");
  CHECK(pal.base.size() == 5);
  CHECK(pal.element.size() == 6);
  json bad = json::parse(read_fixture("palette.json"));
  bad["status"]["correct"] = "#09e73";
  CHECK_FALSE(parse_server_message(bad.dump()));
  bad = json::parse(read_fixture("palette.json"));
  bad["base"].erase("T");
  CHECK_FALSE(parse_server_message(bad.dump()));
  bad = json::parse(read_fixture("palette.json"));
  bad["element"]["X"] = "#000000";
  CHECK_FALSE(parse_server_message(bad.dump()));
}

TEST_CASE("the counts fixture carries its frame and four status counts, bad counts are refused",
          "[protocol]") {
  const json fixture = json::parse(read_fixture("counts.json"));
  auto r = parse_server_message(fixture.dump());
  REQUIRE(r);
  const auto& c = std::get<Counts>(*r.message);
  auto at = [&](const char* key) { return fixture.at(key).get<std::int64_t>(); };
  CHECK(c == Counts{at("frame"), at("correct"), at("single"), at("unbonded"), at("incorrect")});
  for (const char* field : {"frame", "correct", "single", "unbonded", "incorrect"}) {
    INFO(field);
    json bad = fixture;
    bad[field] = -1;
    CHECK(parse_server_message(bad.dump()).error.code == "bad_message");
    bad[field] = 1.5;
    CHECK_FALSE(parse_server_message(bad.dump()));
    bad.erase(field);
    CHECK_FALSE(parse_server_message(bad.dump()));
  }
}

TEST_CASE("pick's seq is optional, picked carries nulls where nothing is picked", "[protocol]") {
  auto fixture = parse_client_message(read_fixture("pick.json"));
  REQUIRE(fixture);
  CHECK(std::get<Pick>(*fixture.message).seq == 57u);
  CHECK(std::get<Pick>(*fixture.message).y == 233.5);
  auto last = parse_client_message(R"({"type":"pick","x":3,"y":4})");
  REQUIRE(last);
  CHECK_FALSE(std::get<Pick>(*last.message).seq);
  CHECK(json::parse(to_json(*last.message)).count("seq") == 0);
  for (const char* bad : {R"({"type":"pick","x":-1,"y":4})", R"({"type":"pick","x":1})",
                          R"({"type":"pick","x":1,"y":2,"seq":-3})", R"({"type":"pick","x":"1","y":2})"}) {
    INFO(bad);
    CHECK(parse_client_message(bad).error.code == "bad_message");
  }

  const json full = json::parse(read_fixture("picked.json"));
  auto picked = parse_server_message(full.dump());
  REQUIRE(picked);
  const auto& p = std::get<Picked>(*picked.message);
  CHECK(p.nucleotide == 417);
  CHECK(p.strand == 3);
  CHECK(p.from_5p == 9);
  CHECK(p.e_hb == Approx(-0.734));
  // Nothing there: every nucleotide field null, and null again on the way out.
  json none = full;
  for (const char* key :
       {"nucleotide", "strand", "base", "from_5p", "status", "partner", "design_partner", "e_hb"})
    none[key] = nullptr;
  auto empty = parse_server_message(none.dump());
  REQUIRE(empty);
  CHECK_FALSE(std::get<Picked>(*empty.message).nucleotide);
  CHECK(json::parse(to_json(*empty.message)) == none);
  json bad = full;
  bad["status"] = "bonded";
  CHECK_FALSE(parse_server_message(bad.dump()));
}

TEST_CASE("select takes strands and nucleotides with a mode and refuses what is out of bounds",
          "[protocol]") {
  auto fixture = parse_client_message(read_fixture("select.json"));
  REQUIRE(fixture);
  const auto& sel = std::get<Select>(*fixture.message);
  CHECK(sel.strands == std::vector<int>{2});
  CHECK(sel.nucleotides == std::vector<std::int64_t>{5, 6, 7});
  CHECK(sel.mode == SelectMode::add);
  // Both lists and the mode are optional: a bare select sets the empty selection.
  auto bare = parse_client_message(R"({"type":"select"})");
  REQUIRE(bare);
  CHECK(std::get<Select>(*bare.message).strands.empty());
  CHECK(std::get<Select>(*bare.message).nucleotides.empty());
  CHECK(std::get<Select>(*bare.message).mode == SelectMode::set);
  auto remove = parse_client_message(R"({"type":"select","nucleotides":[3],"mode":"remove"})");
  REQUIRE(remove);
  CHECK(std::get<Select>(*remove.message).mode == SelectMode::remove);
  for (const char* bad :
       {R"({"type":"select","strands":[-2]})", R"({"type":"select","strands":["1"]})",
        R"({"type":"select","nucleotides":[18446744073709551615]})",
        R"({"type":"select","nucleotides":[4294967296]})", R"({"type":"select","nucleotides":{"0":1}})",
        R"({"type":"select","mode":"SET"})"}) {
    INFO(bad);
    CHECK(parse_client_message(bad).error.code == "bad_message");
  }
  // At most kMaxSelectItems entries in one message, strands and nucleotides together.
  json many = {{"type", "select"}, {"strands", {1}}, {"nucleotides", json::array()}};
  for (std::size_t i = 0; i + 1 < limits::kMaxSelectItems; ++i) many["nucleotides"].push_back(i);
  CHECK(parse_client_message(many.dump()));
  many["nucleotides"].push_back(0);
  CHECK(parse_client_message(many.dump()).error.code == "bad_message");
}

TEST_CASE("filter names statuses once each in the protocol's order", "[protocol]") {
  auto fixture = parse_client_message(read_fixture("filter.json"));
  REQUIRE(fixture);
  CHECK(std::get<Filter>(*fixture.message).statuses == std::vector<std::string>{"correct", "single"});
  auto shuffled =
      parse_client_message(R"({"type":"filter","statuses":["single_bonded","correct","single_bonded"]})");
  REQUIRE(shuffled);
  CHECK(std::get<Filter>(*shuffled.message).statuses == std::vector<std::string>{"correct", "single_bonded"});
  auto none = parse_client_message(R"({"type":"filter","statuses":[]})");
  REQUIRE(none);
  CHECK(std::get<Filter>(*none.message).statuses.empty());
  for (const char* bad : {R"({"type":"filter","statuses":"correct"})", R"({"type":"filter","statuses":[1]})",
                          R"({"type":"filter","statuses":["Correct"]})"}) {
    INFO(bad);
    CHECK(parse_client_message(bad).error.code == "bad_message");
  }
  json long_list = {{"type", "filter"}, {"statuses", json::array()}};
  for (int i = 0; i < 17; ++i) long_list["statuses"].push_back("correct");
  CHECK_FALSE(parse_client_message(long_list.dump()));
}

TEST_CASE("state carries the selection as runs and the filter and both are checked", "[protocol]") {
  const json fixture = json::parse(read_fixture("state.json"));
  auto r = parse_server_message(fixture.dump());
  REQUIRE(r);
  const auto& s = std::get<State>(*r.message);
  CHECK(s.selection.count == 30);
  CHECK(s.selection.strands == std::vector<int>{2});
  CHECK(s.selection.nucleotides == std::vector<NucleotideRange>{{5, 8}, {12, 39}});
  CHECK(s.filter == std::vector<std::string>{"correct", "single"});
  // A state without them (an older server) has no selection and no filter.
  json old = fixture;
  old.erase("selection");
  old.erase("filter");
  auto plain = parse_server_message(old.dump());
  REQUIRE(plain);
  CHECK(std::get<State>(*plain.message).selection == SelectionState{});
  CHECK(std::get<State>(*plain.message).filter.empty());
  // Runs out of order, touching, empty or disagreeing with the count are refused.
  for (const char* runs : {"[[12, 39], [5, 8]]", "[[5, 12], [12, 35]]", "[[5, 5], [12, 42]]",
                           "[[5, 8], [12, 40]]", "[[-1, 2], [12, 40]]", "[[5, 8, 9], [12, 39]]"}) {
    INFO(runs);
    json bad = fixture;
    bad["selection"]["nucleotides"] = json::parse(runs);
    CHECK_FALSE(parse_server_message(bad.dump()));
  }
  json too_many = fixture;
  too_many["selection"]["nucleotides"] = json::array();
  for (std::size_t i = 0; i <= limits::kMaxSelectionRanges; ++i)
    too_many["selection"]["nucleotides"].push_back({2 * i, 2 * i + 1});
  too_many["selection"]["count"] = limits::kMaxSelectionRanges + 1;
  CHECK_FALSE(parse_server_message(too_many.dump()));
  too_many["selection"]["nucleotides"].erase(too_many["selection"]["nucleotides"].size() - 1);
  too_many["selection"]["count"] = limits::kMaxSelectionRanges;
  CHECK(parse_server_message(too_many.dump()));
  json bad_filter = fixture;
  bad_filter["filter"] = {"green"};
  CHECK_FALSE(parse_server_message(bad_filter.dump()));
}

TEST_CASE("malformed client messages give the listed error code", "[protocol]") {
  const json cases = json::parse(read_fixture("other/invalid_client_messages.json"));
  REQUIRE(cases.size() >= 10);
  for (const auto& c : cases) {
    const std::string text = c.at("text");
    INFO(text);
    auto r = parse_client_message(text);
    CHECK_FALSE(r);
    CHECK(r.error.code == c.at("code").get<std::string>());
    CHECK_FALSE(r.error.message.empty());
  }
}

TEST_CASE("optional fields take defaults, JavaScript integral doubles are integers", "[protocol]") {
  auto r = parse_client_message(R"({"type":"level","target":3})");
  REQUIRE(r);
  CHECK(std::get<Level>(*r.message).duration_ms == 0.0);
  auto s = parse_client_message(R"({"type":"seek","frame":12.0})");
  REQUIRE(s);
  CHECK(std::get<Seek>(*s.message).frame == 12);
  CHECK_FALSE(parse_client_message(R"({"type":"seek","frame":12.5})"));
  auto sp = parse_client_message(R"({"type":"speed","frames_per_second":100000})");
  REQUIRE(sp);
  CHECK(std::get<Speed>(*sp.message).frames_per_second == 100000.0);
}

TEST_CASE("garbage never throws", "[protocol]") {
  const char* inputs[] = {"",
                          "null",
                          "{}",
                          "{\"type\":5}",
                          "{\"type\":\"hello\",\"width\":1e400}",
                          "{\"type\":\"strand_order\",\"order\":[1,\"x\"]}",
                          "{\"type\":\"give_control\",\"to\":7}",
                          "\xff\xfe",
                          "{\"type\":\"seek\",\"frame\":1e300}"};
  for (const char* in : inputs) {
    INFO(in);
    CHECK_NOTHROW(parse_client_message(in));
    CHECK_FALSE(parse_client_message(in));
    CHECK_NOTHROW(parse_server_message(in));
  }
}

TEST_CASE("limits.json holds the bounds the C++ validators use", "[protocol]") {
  const json limits = json::parse(read_fixture("other/limits.json"));
  CHECK(limits.at("max_image_side") == kMaxImageSide);
  CHECK(limits.at("max_image_pixels") == kMaxImagePixels);
  // Every bound of the file reaches the generated header (a key CMake does not read fails here).
  namespace l = synopset::protocol::limits;
  CHECK(limits.at("render_queue").at("max_waiting_images") == l::kMaxWaitingImages);
  CHECK(limits.at("render_queue").at("max_images_per_connection") == l::kMaxImagesPerConnection);
  CHECK(limits.at("render_queue").size() == 2);
  const json& video = limits.at("video");
  CHECK(video.at("max_width") == l::kMaxVideoWidth);
  CHECK(video.at("max_height") == l::kMaxVideoHeight);
  CHECK(video.at("max_duration_s") == l::kMaxVideoDurationS);
  CHECK(video.at("max_jobs") == l::kMaxVideoJobs);
  CHECK(video.at("max_jobs_per_connection") == l::kMaxVideoJobsPerConnection);
  CHECK(video.at("keep_files_s") == l::kVideoKeepFilesS);
  CHECK(video.size() == 6);
  const json& compare = limits.at("compare");
  CHECK(compare.at("min_datasets") == l::kMinCompareDatasets);
  CHECK(compare.at("max_datasets") == l::kMaxCompareDatasets);
  CHECK(compare.at("max_name_length") == l::kMaxCompareNameLength);
  CHECK(compare.size() == 3);
  const std::map<std::string, std::size_t> defaults = {
      {"max_connections", l::kMaxConnections},
      {"max_sessions", l::kMaxSessions},
      {"max_message_bytes", l::kMaxMessageBytes},
      {"max_queued_messages", l::kMaxQueuedMessages},
      {"max_request_body_bytes", l::kMaxRequestBodyBytes},
      {"max_request_header_bytes", l::kMaxRequestHeaderBytes}};
  for (const auto& [key, value] : defaults) {
    INFO(key);
    CHECK(limits.at(key) == value);
  }
  const json& selection = limits.at("selection");
  CHECK(selection.at("max_items") == l::kMaxSelectItems);
  CHECK(selection.at("max_ranges") == l::kMaxSelectionRanges);
  CHECK(selection.size() == 2);
  CHECK(limits.size() == defaults.size() + 6);  // + image side, image pixels, render_queue, video, compare,
                                                // selection
  const int side = kMaxImageSide;
  CHECK(image_size_allowed(3840, 2160));
  CHECK_FALSE(image_size_allowed(3841, 2160));
  CHECK(image_size_allowed(side, 1000));
  CHECK_FALSE(image_size_allowed(side + 1, 1));
  CHECK_FALSE(image_size_allowed(0, 10));
  // The largest hello is accepted; one pixel more is refused by its area.
  CHECK(parse_client_message(R"({"type":"hello","width":3840,"height":2160})"));
  CHECK(parse_client_message(R"({"type":"resize","width":3841,"height":2160})").error.code ==
        "image_too_large");
}

TEST_CASE("every error code the server sends has an example that parses", "[protocol]") {
  const json cases = json::parse(read_fixture("other/error_codes.json"));
  std::set<std::string> codes;
  for (const auto& c : cases) {
    auto r = parse_server_message(c.at("message").dump());
    REQUIRE(r);
    REQUIRE(std::holds_alternative<Error>(*r.message));
    codes.insert(std::get<Error>(*r.message).code);
  }
  for (const char* code :
       {"busy", "image_too_large", "bad_message", "not_controller", "bad_selection", "selection_too_large"})
    CHECK(codes.count(code));
}

TEST_CASE("a video job's progress carries its job and state, other stages do not", "[protocol]") {
  const json video = {{"type", "progress"}, {"stage", "video"}, {"done", 12.0}, {"total", 90.0},
                      {"per_second", 6.0},  {"eta_s", 13.0},    {"job", "v3"},  {"state", "rendering"}};
  auto r = parse_server_message(video.dump());
  REQUIRE(r);
  const auto& p = std::get<Progress>(*r.message);
  CHECK(p.stage == Stage::video);
  CHECK(p.job == "v3");
  CHECK(p.state == "rendering");
  CHECK(json::parse(to_json(*r.message)) == video);
  json bad = video;
  bad["state"] = "paused";
  CHECK_FALSE(parse_server_message(bad.dump()));
  bad.erase("state");
  CHECK_FALSE(parse_server_message(bad.dump()));
  const auto bonds = json::parse(to_json(ServerMessage{Progress{Stage::bonds, 1, 2, 3, 4, "v1", "done"}}));
  CHECK_FALSE(bonds.contains("job"));
  CHECK_FALSE(bonds.contains("state"));
}

TEST_CASE("hello.compare and state.compare: the fixtures parse with their values and serialise back",
          "[protocol][compare]") {
  const json hello_fixture = json::parse(read_fixture("other/hello_compare.json"));
  auto hello = parse_client_message(hello_fixture.dump());
  INFO(hello.error.message);
  REQUIRE(hello);
  const auto& join = std::get<Hello>(*hello.message).compare;
  REQUIRE(join);
  CHECK(join->name == hello_fixture["compare"]["name"]);
  CHECK(join->datasets == hello_fixture["compare"]["datasets"].get<std::vector<std::string>>());
  CHECK(join->index == hello_fixture["compare"]["index"]);
  CHECK(join->clock == CompareClock::fraction);
  CHECK(json::parse(to_json(*hello.message)) == hello_fixture);
  // Without a clock the field stays absent (the master's choice, else step, applies).
  json no_clock = hello_fixture;
  no_clock["compare"].erase("clock");
  auto plain = parse_client_message(no_clock.dump());
  REQUIRE(plain);
  CHECK_FALSE(std::get<Hello>(*plain.message).compare->clock);
  CHECK(json::parse(to_json(*plain.message)) == no_clock);
  // A hello without compare has none and writes none.
  auto bare = parse_client_message(read_fixture("hello.json"));
  REQUIRE(bare);
  CHECK_FALSE(std::get<Hello>(*bare.message).compare);
  CHECK(json::parse(to_json(*bare.message)).count("compare") == 0);

  const json state_fixture = json::parse(read_fixture("other/state_compare.json"));
  auto st = parse_server_message(state_fixture.dump());
  INFO(st.error.message);
  REQUIRE(st);
  const auto& c = std::get<State>(*st.message).compare;
  REQUIRE(c);
  CHECK(c->name == state_fixture["compare"]["name"]);
  CHECK(c->index == 1);
  CHECK(c->clock == CompareClock::fraction);
  CHECK(c->master_frame == state_fixture["compare"]["master_frame"]);
  CHECK(c->master_step == state_fixture["compare"]["master_step"]);
  CHECK(json::parse(to_json(*st.message)) == state_fixture);
  auto plain_state = parse_server_message(read_fixture("state.json"));
  REQUIRE(plain_state);
  CHECK_FALSE(std::get<State>(*plain_state.message).compare);
  CHECK(json::parse(to_json(*plain_state.message)).count("compare") == 0);
}

TEST_CASE("hello.compare takes limits.json's bounds on datasets and the name", "[protocol][compare]") {
  std::ifstream in(std::filesystem::path(SYNOPSET_PROTOCOL_FIXTURES) / "other" / "limits.json");
  const json limits = json::parse(in).at("compare");
  auto hello_with = [](std::size_t datasets, std::size_t name_length) {
    json ids = json::array();
    for (std::size_t k = 0; k < datasets; ++k) ids.push_back("run" + std::to_string(k));
    return json{{"type", "hello"},
                {"width", 64},
                {"height", 64},
                {"compare", {{"name", std::string(name_length, 'n')}, {"datasets", ids}, {"index", 0}}}}
        .dump();
  };
  const auto lo = limits.at("min_datasets").get<std::size_t>(),
             hi = limits.at("max_datasets").get<std::size_t>();
  const auto name = limits.at("max_name_length").get<std::size_t>();
  CHECK(parse_client_message(hello_with(lo, name)));
  CHECK(parse_client_message(hello_with(hi, 1)));
  CHECK(parse_client_message(hello_with(lo - 1, 1)).error.code == "bad_message");
  CHECK(parse_client_message(hello_with(hi + 1, 1)).error.code == "bad_message");
  CHECK(parse_client_message(hello_with(lo, name + 1)).error.code == "bad_message");
}
