// antsar::dds::WaitSet, ReadCondition, GuardCondition.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <vector>

#include "launcher/dds/entity.h"

namespace antsar::dds {

// Mask of sample / view / instance states (DDS_*_STATE).
inline constexpr uint32_t kNotReadAnyState =
    DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE;

// A read condition on a reader: triggered while the reader holds samples
// matching mask (default: any not-yet-read sample, valid or an
// instance-state change).
class ReadCondition : public Entity {
 public:
  ReadCondition(dds_entity_t reader, uint32_t mask = kNotReadAnyState);
  template <class R>
  explicit ReadCondition(const R& reader, uint32_t mask = kNotReadAnyState)
      : ReadCondition(reader.handle(), mask) {}
};

// A condition set by hand, e.g. to wake a waiting thread for shutdown.
class GuardCondition : public Entity {
 public:
  explicit GuardCondition(dds_entity_t participant);
  template <class P>
  explicit GuardCondition(const P& participant) : GuardCondition(participant.handle()) {}
  void set(bool triggered = true);
  bool take();  // returns and clears the trigger
};

// Waits for any of the attached conditions (or entities: then their
// enabled status flags). Each attachment has a user token returned by
// wait() when it triggers.
class WaitSet : public Entity {
 public:
  // participant: any entity of the participant to create the waitset in.
  explicit WaitSet(dds_entity_t participant_or_child);
  template <class E>
  explicit WaitSet(const E& e) : WaitSet(e.handle()) {}

  void attach(const Entity& condition, intptr_t token);
  void attach(dds_entity_t condition, intptr_t token);
  void detach(const Entity& condition);

  // Blocks until something triggers or the timeout/deadline passes.
  // Returns the tokens of the triggered attachments (empty on timeout).
  std::vector<intptr_t> wait_for(std::chrono::nanoseconds timeout);
  std::vector<intptr_t> wait_until(std::chrono::steady_clock::time_point deadline);

 private:
  size_t attached_ = 0;
};

// Time left until deadline as Cyclone's relative timeout (>= 0).
dds_duration_t until(std::chrono::steady_clock::time_point deadline);

}  // namespace antsar::dds
