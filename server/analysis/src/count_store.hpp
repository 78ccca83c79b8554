// Private: per-frame, per-strand counts in fixed chunks, so the storage grows without moving rows that
// readers may be looking at. Rows are written by one worker, then published with a release store of the
// frame's done flag; readers check the flag with acquire before reading the row.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <vector>

namespace synopset::analysis::detail {

class CountStore {
 public:
  static constexpr std::size_t kChunkFrames = 4096;

  static constexpr std::size_t kMaxChunks = std::size_t{1} << 16;  // 2.7e8 frames

  CountStore(std::size_t strands, bool narrow)
      : strands_(strands), narrow_(narrow), chunks_(new std::atomic<Chunk*>[kMaxChunks]) {
    for (std::size_t i = 0; i < kMaxChunks; ++i) chunks_[i].store(nullptr, std::memory_order_relaxed);
  }
  ~CountStore() {
    for (std::size_t i = 0; i < kMaxChunks; ++i) delete chunks_[i].load(std::memory_order_relaxed);
  }
  CountStore(const CountStore&) = delete;
  CountStore& operator=(const CountStore&) = delete;

  std::size_t strands() const { return strands_; }
  bool narrow() const { return narrow_; }
  std::size_t capacity() const { return count_.load(std::memory_order_acquire) * kChunkFrames; }
  /// Makes room for frames [0, frames); false when that is more than the store can hold.
  bool grow(std::size_t frames) {
    std::lock_guard lock(grow_mutex_);
    std::size_t n = count_.load(std::memory_order_relaxed);
    while (n * kChunkFrames < frames) {
      if (n == kMaxChunks) return false;
      chunks_[n].store(new Chunk(strands_, narrow_), std::memory_order_release);
      count_.store(++n, std::memory_order_release);
    }
    return true;
  }
  /// Writes frame f's three rows (bonded, correct, inter) and its step, then marks it done. Returns false
  /// when it was already done.
  bool write(std::size_t f, std::int64_t step, const std::uint32_t* bonded, const std::uint32_t* correct,
             const std::uint32_t* inter) {
    Chunk& c = chunk(f);
    const std::size_t k = f % kChunkFrames;
    if (c.done[k].load(std::memory_order_acquire)) return false;
    c.steps[k] = step;
    for (std::size_t s = 0; s < strands_; ++s) {
      c.set(0, k * strands_ + s, bonded[s]);
      c.set(1, k * strands_ + s, correct[s]);
      c.set(2, k * strands_ + s, inter[s]);
    }
    c.done[k].store(1, std::memory_order_release);
    return true;
  }
  bool done(std::size_t f) const {
    if (f >= capacity()) return false;
    return chunk(f).done[f % kChunkFrames].load(std::memory_order_acquire) != 0;
  }
  /// which: 0 bonded, 1 correct, 2 inter. Only for done frames.
  std::uint32_t get(std::size_t f, std::size_t s, int which) const {
    return chunk(f).get(which, (f % kChunkFrames) * strands_ + s);
  }
  std::int64_t step(std::size_t f) const { return chunk(f).steps[f % kChunkFrames]; }

 private:
  struct Chunk {
    Chunk(std::size_t strands, bool narrow) : narrow(narrow), done(kChunkFrames), steps(kChunkFrames) {
      for (int w = 0; w < 3; ++w) {
        if (narrow)
          small[w].resize(kChunkFrames * strands);
        else
          wide[w].resize(kChunkFrames * strands);
      }
    }
    void set(int w, std::size_t i, std::uint32_t v) {
      if (narrow)
        small[w][i] = static_cast<std::uint16_t>(v);
      else
        wide[w][i] = v;
    }
    std::uint32_t get(int w, std::size_t i) const { return narrow ? small[w][i] : wide[w][i]; }
    bool narrow;
    std::vector<std::atomic<std::uint8_t>> done;
    std::vector<std::int64_t> steps;
    std::vector<std::uint16_t> small[3];
    std::vector<std::uint32_t> wide[3];
  };
  // Chunks never move once published, so readers need no lock.
  Chunk& chunk(std::size_t f) const { return *chunks_[f / kChunkFrames].load(std::memory_order_acquire); }

  std::size_t strands_;
  bool narrow_;
  std::mutex grow_mutex_;
  std::atomic<std::size_t> count_{0};
  std::unique_ptr<std::atomic<Chunk*>[]> chunks_;
};

}  // namespace synopset::analysis::detail
