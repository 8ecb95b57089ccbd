#include "rvio/sim/pipeline/shared_pyramids.h"

#include <algorithm>

namespace rvio::sim {

struct SharedPyramids::Slot {
  TimeNs t_ns = 0;
  const uchar* data = nullptr;
  int levels = 0;
  std::once_flag once;
  estimator::vision::ImagePyramid pyramid;
};

SharedPyramids::SharedPyramids(std::size_t keep) : keep_(std::max<std::size_t>(keep, 1)) {}

std::shared_ptr<const estimator::vision::ImagePyramid> SharedPyramids::get(const Image& image,
                                                                           int levels) {
  std::shared_ptr<Slot> slot;
  {
    std::lock_guard lock(mutex_);
    for (auto it = slots_.rbegin(); it != slots_.rend() && !slot; ++it) {
      if ((*it)->t_ns == image.t_ns && (*it)->data == image.gray.data && (*it)->levels == levels) {
        slot = *it;
      }
    }
    if (!slot) {
      slot = std::make_shared<Slot>();
      slot->t_ns = image.t_ns;
      slot->data = image.gray.data;
      slot->levels = levels;
      slots_.push_back(slot);
      if (slots_.size() > keep_) slots_.pop_front();
      ++built_;
    }
  }
  // outside the lock: other images' callers need not wait for this build
  std::call_once(slot->once, [&] { slot->pyramid.build(image.gray, levels); });
  return std::shared_ptr<const estimator::vision::ImagePyramid>(slot, &slot->pyramid);
}

uint64_t SharedPyramids::built() const {
  std::lock_guard lock(mutex_);
  return built_;
}

}  // namespace rvio::sim
