#include "launcher/dds/waitset.h"

#include <algorithm>

#include "launcher/dds/error.h"

namespace antsar::dds {

dds_duration_t until(std::chrono::steady_clock::time_point deadline) {
  const auto left = deadline - std::chrono::steady_clock::now();
  if (left <= std::chrono::steady_clock::duration::zero()) return 0;
  if (left >= std::chrono::hours(24 * 365)) return DDS_INFINITY;
  return std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
}

ReadCondition::ReadCondition(dds_entity_t reader, uint32_t mask)
    : Entity(check(dds_create_readcondition(reader, mask), "dds_create_readcondition")) {}

GuardCondition::GuardCondition(dds_entity_t participant)
    : Entity(check(dds_create_guardcondition(participant), "dds_create_guardcondition")) {}

void GuardCondition::set(bool triggered) {
  check(dds_set_guardcondition(h_, triggered), "dds_set_guardcondition");
}

bool GuardCondition::take() {
  bool t = false;
  check(dds_take_guardcondition(h_, &t), "dds_take_guardcondition");
  return t;
}

WaitSet::WaitSet(dds_entity_t e)
    : Entity(check(dds_create_waitset(check(dds_get_participant(e), "dds_get_participant")),
                   "dds_create_waitset")) {}

void WaitSet::attach(const Entity& condition, intptr_t token) { attach(condition.handle(), token); }

void WaitSet::attach(dds_entity_t condition, intptr_t token) {
  check(dds_waitset_attach(h_, condition, token), "dds_waitset_attach");
  ++attached_;
}

void WaitSet::detach(const Entity& condition) {
  check(dds_waitset_detach(h_, condition.handle()), "dds_waitset_detach");
  if (attached_ > 0) --attached_;
}

std::vector<intptr_t> WaitSet::wait_for(std::chrono::nanoseconds timeout) {
  return wait_until(std::chrono::steady_clock::now() + timeout);
}

std::vector<intptr_t> WaitSet::wait_until(std::chrono::steady_clock::time_point deadline) {
  std::vector<dds_attach_t> xs(std::max<size_t>(attached_, 1));
  const dds_return_t n =
      check(dds_waitset_wait(h_, xs.data(), xs.size(), until(deadline)), "dds_waitset_wait");
  std::vector<intptr_t> r;
  for (dds_return_t i = 0; i < n && static_cast<size_t>(i) < xs.size(); ++i) r.push_back(xs[i]);
  return r;
}

}  // namespace antsar::dds
