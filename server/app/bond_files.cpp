// The per-frame files of `synopset bonds`: pairs, the analysis tools' bond_analysis JSON, SynopFrame's
// status trajectory. One pass, frames in parallel blocks, written in frame order.
#include "bond_files.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string_view>

#include <nlohmann/json.hpp>

#include "synopset/analysis/status.hpp"

namespace synopset::app {
namespace {

namespace an = synopset::analysis;
namespace tr = synopset::trajectory;

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  out.append(buf, end);
}

// An output file that names itself in its errors.
class OutputFile {
 public:
  explicit OutputFile(const std::filesystem::path& path)
      : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
    if (!out_) fail("cannot write file");
  }
  void write(std::string_view text) { out_.write(text.data(), static_cast<std::streamsize>(text.size())); }
  void close() {
    if (!out_.flush()) fail("write failed");
    out_.close();
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw an::AnalysisError(path_.string() + ":0: " + why);
  }
  std::filesystem::path path_;
  std::ofstream out_;
};

// A JSON array's elements, comma-separated, kept in a temporary file until copied out (bounded memory).
class ArraySpool {
 public:
  ArraySpool() : file_(std::tmpfile()) {
    if (file_ == nullptr) throw an::AnalysisError("bonds: cannot create a temporary file");
  }
  ~ArraySpool() { std::fclose(file_); }
  ArraySpool(const ArraySpool&) = delete;
  ArraySpool& operator=(const ArraySpool&) = delete;

  void add(std::int64_t v) {
    text_.clear();
    if (count_++ > 0) text_ += ',';
    append_int(text_, v);
    std::fwrite(text_.data(), 1, text_.size(), file_);
  }
  void copy_to(OutputFile& out) {
    if (std::fflush(file_) != 0 || std::ferror(file_))
      throw an::AnalysisError("bonds: temporary file failed");
    std::rewind(file_);
    std::string block(1 << 16, '\0');
    for (std::size_t got; (got = std::fread(block.data(), 1, block.size(), file_)) > 0;)
      out.write(std::string_view(block.data(), got));
  }

 private:
  std::FILE* file_;
  std::string text_;
  std::size_t count_ = 0;
};

class PairsOutSink final : public FrameSink {
 public:
  explicit PairsOutSink(const std::filesystem::path& path) : out_(path) {}
  void frame(std::size_t, std::int64_t step, const std::vector<an::Pair>& pairs) override {
    text_ = "# step ";
    append_int(text_, step);
    text_ += '\n';
    for (const auto& p : pairs) {
      append_int(text_, p.i);
      text_ += ' ';
      append_int(text_, p.j);
      text_ += '\n';
    }
    out_.write(text_);
  }
  void finish() override { out_.close(); }

 private:
  OutputFile out_;
  std::string text_;
};

nlohmann::json meta_json(const BondFileMeta& m, std::size_t designed_pairs) {
  nlohmann::json steps = nlohmann::json::array();
  if (m.frames > 0) steps = {m.first_step, m.last_step};
  return {
      {"dataset", m.trajectory},
      {"topology", m.topology},
      {"from", 0},
      {"to", m.frames},
      {"steps", steps},
      {"model", std::string(an::to_string(m.model))},
      {"design_source", m.design_source},
      {"designed_pairs", designed_pairs},
      {"units", "base pairs per frame, each counted once as oxDNA_analysis_tools bond_analysis counts them"}};
}

class BondAnalysisSink final : public FrameSink {
 public:
  BondAnalysisSink(const std::filesystem::path& path, const an::Design& design, BondFileMeta meta)
      : out_(path), design_(design), meta_(std::move(meta)) {
    out_.write("{\"total_bonds\":[");
  }
  void frame(std::size_t index, std::int64_t, const std::vector<an::Pair>& pairs) override {
    const an::DesignPairCounts c = an::count_design_pairs(design_, pairs);
    text_.clear();
    if (index > 0) text_ += ',';
    append_int(text_, c.total);
    out_.write(text_);
    correct_.add(c.correct);
    incorrect_.add(c.incorrect);
  }
  void finish() override {
    out_.write("],\"correct_bonds\":[");
    correct_.copy_to(out_);
    out_.write("],\"incorrect_bonds\":[");
    incorrect_.copy_to(out_);
    out_.write("],\"meta\":" + meta_json(meta_, design_.pairs().size()).dump() + "}\n");
    out_.close();
  }

 private:
  OutputFile out_;
  const an::Design& design_;
  BondFileMeta meta_;
  ArraySpool correct_, incorrect_;
  std::string text_;
};

class SynopframeSink final : public FrameSink {
 public:
  SynopframeSink(const std::filesystem::path& path, const tr::Topology& topology, const an::Design& design)
      : out_(path), topology_(topology), design_(design) {}
  void frame(std::size_t, std::int64_t step, const std::vector<an::Pair>& pairs) override {
    an::compute_status_into(topology_, design_, pairs, status_, partner_);
    text_ = "t = ";
    append_int(text_, step);
    text_ += '\n';
    for (std::size_t i = 0; i < status_.size(); ++i) {
      append_int(text_, an::synopframe_code(status_[i]));
      if (status_[i] == an::Status::correct) {
        text_ += ' ';
        append_int(text_, partner_[i]);
      }
      text_ += '\n';
    }
    out_.write(text_);
  }
  void finish() override { out_.close(); }

 private:
  OutputFile out_;
  const tr::Topology& topology_;
  const an::Design& design_;
  std::vector<an::Status> status_;
  std::vector<std::int32_t> partner_;
  std::string text_;
};

an::BondProgress progress_at(std::size_t done, std::size_t total,
                             std::chrono::steady_clock::time_point start) {
  an::BondProgress p;
  p.done = done;
  p.total = total;
  p.complete = done == total;
  p.fraction = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  p.frames_per_second = s > 0 ? static_cast<double>(done) / s : 0.0;
  p.eta_s = p.frames_per_second > 0 ? static_cast<double>(total - done) / p.frames_per_second : 0.0;
  return p;
}

}  // namespace

std::unique_ptr<FrameSink> pairs_out_sink(const std::filesystem::path& path) {
  return std::make_unique<PairsOutSink>(path);
}

std::unique_ptr<FrameSink> bond_analysis_sink(const std::filesystem::path& path, const an::Design& design,
                                              BondFileMeta meta) {
  return std::make_unique<BondAnalysisSink>(path, design, std::move(meta));
}

std::unique_ptr<FrameSink> synopframe_sink(const std::filesystem::path& path, const tr::Topology& topology,
                                           const an::Design& design) {
  return std::make_unique<SynopframeSink>(path, topology, design);
}

void write_design_pairs(const std::filesystem::path& path, const an::Design& design) {
  OutputFile out(path);
  std::string text;
  for (const auto& [i, j] : design.pairs()) {
    append_int(text, i);
    text += ' ';
    append_int(text, j);
    text += '\n';
  }
  out.write(text);
  out.close();
}

void write_frame_files(const tr::TrajectoryStore& store, const tr::Topology& topology,
                       const an::PairingSettings& settings, parallel::ThreadBudget& budget,
                       const std::vector<std::unique_ptr<FrameSink>>& sinks,
                       const std::function<void(const an::BondProgress&)>& progress) {
  constexpr std::size_t kChunk = 16;  // frames per parallel_for chunk (one PairFinder each)
  const std::size_t frames = store.frame_count();
  const std::size_t block = 4 * kChunk * static_cast<std::size_t>(budget.threads());
  std::vector<std::vector<an::Pair>> pairs(block);
  std::vector<std::int64_t> steps(block);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t first = 0; first < frames; first += block) {
    const std::size_t n = std::min(block, frames - first);
    parallel::parallel_for(budget, n, kChunk, [&](std::size_t b, std::size_t e) {
      an::PairFinder finder(topology, settings);
      tr::Frame frame;
      for (std::size_t k = b; k < e; ++k) {
        store.read_frame(first + k, frame);
        finder.find_into(frame, pairs[k]);
        steps[k] = frame.step;
      }
    });
    for (std::size_t k = 0; k < n; ++k)
      for (const auto& sink : sinks) sink->frame(first + k, steps[k], pairs[k]);
    if (progress) progress(progress_at(first + n, frames, start));
  }
  for (const auto& sink : sinks) sink->finish();
}

}  // namespace synopset::app
