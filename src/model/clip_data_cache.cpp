#include "model/clip_data_cache.hpp"

#include <algorithm>

namespace hrt {

namespace {

bool sameKey(const std::vector<uint32_t>& stored, ClipDataCache::Key key) {
  size_t at = 0;
  for (std::span<const uint32_t> part : key) {
    if (stored.size() - at < part.size() || !std::equal(part.begin(), part.end(), stored.begin() + at)) return false;
    at += part.size();
  }
  return at == stored.size();
}

}  // namespace

ClipDataCache::Entry& ClipDataCache::entry(ClipPart part, Index clip, Key key) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::unique_ptr<Entry>>& list = entries_[{part, clip}];
  for (const auto& e : list) {
    if (sameKey(e->key, key)) return *e;
  }
  auto e = std::make_unique<Entry>();
  for (std::span<const uint32_t> k : key) e->key.insert(e->key.end(), k.begin(), k.end());
  list.push_back(std::move(e));
  return *list.back();
}

size_t ClipDataCache::size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  size_t n = 0;
  for (const auto& [where, list] : entries_) n += list.size();
  return n;
}

// ---- the Project's slot ----------------------------------------------------------------------

ClipDataCacheSlot::ClipDataCacheSlot(ClipDataCacheSlot&& other) noexcept
    : cache_(other.cache_.exchange(nullptr, std::memory_order_acq_rel)) {}

ClipDataCacheSlot& ClipDataCacheSlot::operator=(const ClipDataCacheSlot& other) {
  if (this != &other) delete cache_.exchange(nullptr, std::memory_order_acq_rel);
  return *this;
}

ClipDataCacheSlot& ClipDataCacheSlot::operator=(ClipDataCacheSlot&& other) noexcept {
  if (this != &other) delete cache_.exchange(other.cache_.exchange(nullptr, std::memory_order_acq_rel));
  return *this;
}

ClipDataCacheSlot::~ClipDataCacheSlot() { delete cache_.load(std::memory_order_acquire); }

ClipDataCache& ClipDataCacheSlot::get() const {
  ClipDataCache* c = cache_.load(std::memory_order_acquire);
  if (c) return *c;
  auto made = std::make_unique<ClipDataCache>();
  if (cache_.compare_exchange_strong(c, made.get(), std::memory_order_acq_rel)) return *made.release();
  return *c;   // another thread made it first
}

}  // namespace hrt
