#include "core/model/compiled_model.h"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <vector>

namespace gyrocomp {
namespace {

// The members' shapes and parameters, in order: equal keys, equal tables.
std::vector<double> KeyOf(const Model& model) {
  std::vector<double> key;
  for (const Network& net : model.ensemble) {
    for (int size : net.layer_sizes()) key.push_back(static_cast<double>(size));
    key.insert(key.end(), net.params().data(), net.params().data() + net.params().size());
  }
  return key;
}

constexpr std::size_t kKeptAlive = 8;

struct Entry {
  std::vector<double> key;
  std::weak_ptr<const CompiledEnsemble> compiled;
};

}  // namespace

std::shared_ptr<const CompiledEnsemble> CompiledEnsembleOf(const Model& model) {
  if (!model.anchored) return nullptr;
  static std::mutex* const mu = new std::mutex();
  static std::vector<Entry>* const cache = new std::vector<Entry>();
  static auto* const recent = new std::deque<std::shared_ptr<const CompiledEnsemble>>();
  std::vector<double> key = KeyOf(model);
  std::lock_guard<std::mutex> lock(*mu);
  std::erase_if(*cache, [](const Entry& e) { return e.compiled.expired(); });
  for (const Entry& e : *cache) {
    // Bitwise: -0 and +0, or two NaNs, are different parameters here.
    if (e.key.size() == key.size() &&
        std::equal(e.key.begin(), e.key.end(), key.begin(), [](double a, double b) {
          return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
        })) {
      if (auto compiled = e.compiled.lock()) return compiled;
    }
  }
  std::shared_ptr<const CompiledEnsemble> compiled = CompiledEnsemble::Create(model.ensemble);
  if (compiled == nullptr) return nullptr;
  cache->push_back({std::move(key), compiled});
  // The last kKeptAlive built stay alive without a stream, so a model whose
  // streams come and go one at a time is not compiled again for each.
  recent->push_back(compiled);
  if (recent->size() > kKeptAlive) recent->pop_front();
  return compiled;
}

}  // namespace gyrocomp
