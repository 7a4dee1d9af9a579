// A fixed-capacity ring of transitions, in flat float arrays (what both SAC's buffer and an
// offline dataset hold), with batches drawn from the trainer's seeded generator.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::learning {

struct Batch {
  torch::Tensor obs, act, reward, next_obs, done;  // [B, 30], [B, 3], [B, 1], [B, 30], [B, 1]
  // [B, 1]: 1 where the actor may clone the logged action, 0 where not (offline, rows of the
  // sources that `clone_sources` leaves out); undefined: every row may be cloned.
  torch::Tensor clone;
};

class ReplayBuffer {
 public:
  explicit ReplayBuffer(std::size_t capacity);

  // `clonable` false: batches mark the row as one the actor must not clone (Batch::clone).
  void add(const float* obs, const float* act, float reward, const float* next_obs, bool terminal,
           bool clonable = true);
  Batch sample(std::size_t batch, sim::Rng& rng) const;
  // A batch of the given rows only (indices into this buffer), drawn as sample() draws from a
  // buffer holding just those rows, in that order: a part of the data without a copy of it.
  Batch sample_among(const std::vector<std::size_t>& rows, std::size_t batch, sim::Rng& rng) const;
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }

  // Binary file with a header (layout name, version, width, capacity, size, position); written
  // atomically. load() refuses another layout or a truncated file. The clonable marks are not
  // saved (only offline training sets them, from its dataset, which it never saves): a loaded
  // buffer's rows are all clonable.
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  static constexpr int kObs = kObservationWidth, kAct = kActionWidth;
  // `batch` rows, the k-th the row row_of(k) chose.
  template <typename RowOf>
  Batch gather(std::size_t batch, RowOf row_of) const;
  std::size_t capacity_, size_ = 0, next_ = 0;
  std::vector<float> obs_, act_, reward_, next_obs_, done_;
  std::vector<std::uint8_t> clonable_;
  bool marks_rows_ = false;  // some row was added unclonable: batches carry Batch::clone
};

}  // namespace auvnav::learning
