#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <auvnav/learning/data/replay.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {
namespace {

// Format 2 adds the layout's name (kNameBytes, NUL-padded); format 1 held auvnav-paper only.
constexpr char kMagic[8] = {'A', 'U', 'V', 'R', 'P', 'L', 'Y', '2'};
constexpr char kMagicFormat1[8] = {'A', 'U', 'V', 'R', 'P', 'L', 'Y', '1'};
constexpr std::size_t kNameBytes = 32;

template <class T>
void put(std::ostringstream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T>
void get(std::istream& in, T& v, const std::string& path) {
  if (!in.read(reinterpret_cast<char*>(&v), sizeof(T))) {
    throw std::runtime_error(path + ": replay file cut short");
  }
}

// One of n rows, uniformly (the modulo guards uniform() == 1 after rounding).
std::size_t draw_index(std::size_t n, sim::Rng& rng) {
  return static_cast<std::size_t>(rng.uniform() * static_cast<double>(n)) % n;
}

}  // namespace

ReplayBuffer::ReplayBuffer(std::size_t capacity, const ObservationLayout& layout)
    : layout_(&layout),
      obs_width_(static_cast<std::size_t>(layout.width)),
      capacity_(capacity),
      obs_(capacity * obs_width_),
      act_(capacity * kAct),
      reward_(capacity),
      next_obs_(capacity * obs_width_),
      done_(capacity),
      clonable_(capacity, 1) {
  if (capacity == 0) throw std::invalid_argument("ReplayBuffer: capacity must be > 0");
}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* next_obs,
                       bool terminal, bool clonable) {
  const std::size_t i = next_;
  clonable_[i] = clonable ? 1 : 0;
  marks_rows_ = marks_rows_ || !clonable;
  std::memcpy(&obs_[i * obs_width_], obs, obs_width_ * sizeof(float));
  std::memcpy(&act_[i * kAct], act, kAct * sizeof(float));
  std::memcpy(&next_obs_[i * obs_width_], next_obs, obs_width_ * sizeof(float));
  reward_[i] = reward;
  done_[i] = terminal ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

template <typename RowOf>
Batch ReplayBuffer::gather(std::size_t batch, RowOf row_of) const {
  const auto b = static_cast<long>(batch);
  const auto w = static_cast<long>(obs_width_);
  Batch out{torch::empty({b, w}), torch::empty({b, kAct}), torch::empty({b, 1}),
            torch::empty({b, w}), torch::empty({b, 1}),    torch::Tensor()};
  float *o = out.obs.data_ptr<float>(), *a = out.act.data_ptr<float>(),
        *r = out.reward.data_ptr<float>(), *n = out.next_obs.data_ptr<float>(),
        *d = out.done.data_ptr<float>();
  if (marks_rows_) out.clone = torch::empty({b, 1});
  float* c = marks_rows_ ? out.clone.data_ptr<float>() : nullptr;
  for (std::size_t k = 0; k < batch; ++k) {
    const std::size_t i = row_of();
    std::memcpy(o + k * obs_width_, &obs_[i * obs_width_], obs_width_ * sizeof(float));
    std::memcpy(a + k * kAct, &act_[i * kAct], kAct * sizeof(float));
    std::memcpy(n + k * obs_width_, &next_obs_[i * obs_width_], obs_width_ * sizeof(float));
    r[k] = reward_[i];
    d[k] = done_[i];
    if (c) c[k] = clonable_[i];
  }
  return out;
}

Batch ReplayBuffer::sample(std::size_t batch, sim::Rng& rng) const {
  // A draw from nothing divided by zero (SIGFPE) before this check.
  if (size_ == 0) throw std::logic_error("ReplayBuffer::sample: the buffer holds no transitions");
  return gather(batch, [&] { return draw_index(size_, rng); });
}

Batch ReplayBuffer::sample_among(const std::vector<std::size_t>& rows, std::size_t batch,
                                 sim::Rng& rng) const {
  if (rows.empty()) throw std::invalid_argument("ReplayBuffer::sample_among: no rows to draw from");
  return gather(batch, [&] { return rows[draw_index(rows.size(), rng)]; });
}

void ReplayBuffer::save(const std::string& path) const {
  std::ostringstream out(std::ios::binary);
  out.write(kMagic, sizeof(kMagic));
  char name[kNameBytes] = {};
  std::strncpy(name, layout_->name, kNameBytes - 1);
  out.write(name, kNameBytes);
  put(out, static_cast<std::int32_t>(layout_->version));
  put(out, static_cast<std::int32_t>(obs_width_));
  put(out, static_cast<std::uint64_t>(capacity_));
  put(out, static_cast<std::uint64_t>(size_));
  put(out, static_cast<std::uint64_t>(next_));
  auto write = [&](const std::vector<float>& v, std::size_t per) {
    out.write(reinterpret_cast<const char*>(v.data()),
              static_cast<std::streamsize>(size_ * per * sizeof(float)));
  };
  write(obs_, obs_width_), write(act_, kAct), write(reward_, 1), write(next_obs_, obs_width_),
      write(done_, 1);
  sim::write_file_atomically(path, out.str());
}

void ReplayBuffer::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the replay file");
  char magic[8];
  if (!in.read(magic, 8) ||
      (std::memcmp(magic, kMagic, 8) != 0 && std::memcmp(magic, kMagicFormat1, 8) != 0)) {
    throw std::runtime_error(path + ": not an auvnav replay file");
  }
  std::string name = kPaperLayout.name;
  if (std::memcmp(magic, kMagic, 8) == 0) {
    char field[kNameBytes];
    if (!in.read(field, kNameBytes)) throw std::runtime_error(path + ": replay file cut short");
    if (std::find(field, field + kNameBytes, '\0') == field + kNameBytes)
      throw std::runtime_error(path + ": the replay file's layout name is not terminated");
    name = field;
  }
  std::int32_t version = 0, width = 0;
  std::uint64_t capacity = 0, size = 0, next = 0;
  get(in, version, path), get(in, width, path), get(in, capacity, path), get(in, size, path),
      get(in, next, path);
  require_layout(*layout_, name, version, width, path);
  if (capacity != capacity_)
    throw std::runtime_error(path + ": replay capacity " + std::to_string(capacity) +
                             " differs from the configured " + std::to_string(capacity_));
  if (size > capacity || next >= capacity || (size < capacity && next != size))
    throw std::runtime_error(path + ": the header's size " + std::to_string(size) +
                             " and position " + std::to_string(next) + " do not fit capacity " +
                             std::to_string(capacity) + " (a damaged replay file)");
  // Read whole and checked before anything changes: a file cut short or holding NaN leaves the
  // buffer as it was (a NaN in a resumed buffer trained a NaN policy).
  std::vector<float> obs, act, reward, next_obs, done;
  auto read = [&](std::vector<float>& v, std::size_t per, const char* what) {
    v.resize(size * per);
    if (!in.read(reinterpret_cast<char*>(v.data()),
                 static_cast<std::streamsize>(v.size() * sizeof(float))))
      throw std::runtime_error(path + ": replay file cut short");
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i]))
        throw std::runtime_error(path + ": row " + std::to_string(i / per) + " of " + what +
                                 " is not finite (a damaged replay file)");
  };
  read(obs, obs_width_, "observations"), read(act, kAct, "actions"), read(reward, 1, "rewards"),
      read(next_obs, obs_width_, "next observations"), read(done, 1, "done flags");
  if (in.peek() != std::char_traits<char>::eof())
    throw std::runtime_error(path + ": bytes after the last row (a damaged replay file)");
  std::copy(obs.begin(), obs.end(), obs_.begin());
  std::copy(act.begin(), act.end(), act_.begin());
  std::copy(reward.begin(), reward.end(), reward_.begin());
  std::copy(next_obs.begin(), next_obs.end(), next_obs_.begin());
  std::copy(done.begin(), done.end(), done_.begin());
  size_ = size, next_ = next;
  std::fill(clonable_.begin(), clonable_.end(), 1);
  marks_rows_ = false;
}

}  // namespace auvnav::learning
