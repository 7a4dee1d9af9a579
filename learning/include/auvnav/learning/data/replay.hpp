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

// Transitions drawn from a buffer, one row each: observation, action, reward, next observation
// and whether the transition was terminal (1) or not (0).
struct Batch {
  torch::Tensor obs, act, reward, next_obs, done;  // [B, W], [B, 3], [B, 1], [B, W], [B, 1]
  // [B, 1]: 1 where the actor may clone the logged action, 0 where not (offline, rows of the
  // sources that `clone_sources` leaves out); undefined: every row may be cloned.
  torch::Tensor clone;
};

class ReplayBuffer {
 public:
  // An empty buffer of `capacity` transitions of `layout`'s observations, all of its memory
  // allocated here. @throws std::invalid_argument when capacity is 0.
  explicit ReplayBuffer(std::size_t capacity, const ObservationLayout& layout = kPaperLayout);

  const ObservationLayout& layout() const { return *layout_; }

  // Copies one transition in (layout().width floats at `obs` and `next_obs`, kActionWidth at
  // `act`), over the oldest once the buffer is full. `clonable` false: batches mark the row as
  // one the actor must not clone (Batch::clone).
  void add(const float* obs, const float* act, float reward, const float* next_obs, bool terminal,
           bool clonable = true);
  // `batch` rows drawn uniformly with replacement, every draw from `rng`.
  // @throws std::logic_error when the buffer is empty.
  Batch sample(std::size_t batch, sim::Rng& rng) const;
  // A batch of the given rows only (indices into this buffer, below size()), drawn as sample()
  // draws from a buffer holding just those rows, in that order: a part of the data without a
  // copy of it (the rows are not checked here, for speed). @throws std::invalid_argument for no
  // rows.
  Batch sample_among(const std::vector<std::size_t>& rows, std::size_t batch, sim::Rng& rng) const;
  // Transitions held (at most the capacity).
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }

  // Binary file with a header (a magic word, the observation layout's name, version and width,
  // capacity, size, position) and the rows held; written atomically. The clonable marks are not
  // saved (only offline training sets them, from its dataset, which it never saves): a loaded
  // buffer's rows are all clonable.
  // @throws std::runtime_error naming the file when it cannot be written.
  void save(const std::string& path) const;
  // Replaces the contents with a file save() wrote, into a buffer of the same capacity.
  // @throws std::runtime_error naming the file when it cannot be opened, is no replay file, is of
  // another observation layout or capacity, or is cut short. Files of the first format (no
  // layout name) hold auvnav-paper observations.
  void load(const std::string& path);

 private:
  static constexpr int kAct = kActionWidth;
  const ObservationLayout* layout_;
  std::size_t obs_width_;
  // `batch` rows, the k-th the row row_of(k) chose.
  template <typename RowOf>
  Batch gather(std::size_t batch, RowOf row_of) const;
  std::size_t capacity_, size_ = 0, next_ = 0;
  std::vector<float> obs_, act_, reward_, next_obs_, done_;
  std::vector<std::uint8_t> clonable_;
  bool marks_rows_ = false;  // some row was added unclonable: batches carry Batch::clone
};

}  // namespace auvnav::learning
