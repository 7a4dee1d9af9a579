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

constexpr char kMagic[8] = {'A', 'U', 'V', 'R', 'P', 'L', 'Y', '1'};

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

ReplayBuffer::ReplayBuffer(std::size_t capacity)
    : capacity_(capacity),
      obs_(capacity * kObs),
      act_(capacity * kAct),
      reward_(capacity),
      next_obs_(capacity * kObs),
      done_(capacity),
      clonable_(capacity, 1) {
  if (capacity == 0) throw std::invalid_argument("ReplayBuffer: capacity must be > 0");
}

void ReplayBuffer::add(const float* obs, const float* act, float reward, const float* next_obs,
                       bool terminal, bool clonable) {
  const std::size_t i = next_;
  clonable_[i] = clonable ? 1 : 0;
  marks_rows_ = marks_rows_ || !clonable;
  std::memcpy(&obs_[i * kObs], obs, kObs * sizeof(float));
  std::memcpy(&act_[i * kAct], act, kAct * sizeof(float));
  std::memcpy(&next_obs_[i * kObs], next_obs, kObs * sizeof(float));
  reward_[i] = reward;
  done_[i] = terminal ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_) ++size_;
}

template <typename RowOf>
Batch ReplayBuffer::gather(std::size_t batch, RowOf row_of) const {
  const auto b = static_cast<long>(batch);
  Batch out{torch::empty({b, kObs}), torch::empty({b, kAct}), torch::empty({b, 1}),
            torch::empty({b, kObs}), torch::empty({b, 1}),    torch::Tensor()};
  float *o = out.obs.data_ptr<float>(), *a = out.act.data_ptr<float>(),
        *r = out.reward.data_ptr<float>(), *n = out.next_obs.data_ptr<float>(),
        *d = out.done.data_ptr<float>();
  if (marks_rows_) out.clone = torch::empty({b, 1});
  float* c = marks_rows_ ? out.clone.data_ptr<float>() : nullptr;
  for (std::size_t k = 0; k < batch; ++k) {
    const std::size_t i = row_of();
    std::memcpy(o + k * kObs, &obs_[i * kObs], kObs * sizeof(float));
    std::memcpy(a + k * kAct, &act_[i * kAct], kAct * sizeof(float));
    std::memcpy(n + k * kObs, &next_obs_[i * kObs], kObs * sizeof(float));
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
  put(out, static_cast<std::int32_t>(kPaperLayout.version));
  put(out, static_cast<std::int32_t>(kObs));
  put(out, static_cast<std::uint64_t>(capacity_));
  put(out, static_cast<std::uint64_t>(size_));
  put(out, static_cast<std::uint64_t>(next_));
  auto write = [&](const std::vector<float>& v, std::size_t per) {
    out.write(reinterpret_cast<const char*>(v.data()),
              static_cast<std::streamsize>(size_ * per * sizeof(float)));
  };
  write(obs_, kObs), write(act_, kAct), write(reward_, 1), write(next_obs_, kObs), write(done_, 1);
  sim::write_file_atomically(path, out.str());
}

void ReplayBuffer::load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the replay file");
  char magic[8];
  if (!in.read(magic, 8) || std::memcmp(magic, kMagic, 8) != 0) {
    throw std::runtime_error(path + ": not an auvnav replay file");
  }
  std::int32_t version = 0, width = 0;
  std::uint64_t capacity = 0, size = 0, next = 0;
  get(in, version, path), get(in, width, path), get(in, capacity, path), get(in, size, path),
      get(in, next, path);
  require_layout(kPaperLayout.name, version, width, path);
  if (capacity != capacity_ || size > capacity || next >= capacity) {
    throw std::runtime_error(path + ": replay capacity " + std::to_string(capacity) +
                             " differs from the configured " + std::to_string(capacity_));
  }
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
  read(obs, kObs, "observations"), read(act, kAct, "actions"), read(reward, 1, "rewards"),
      read(next_obs, kObs, "next observations"), read(done, 1, "done flags");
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
