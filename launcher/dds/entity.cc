#include "launcher/dds/entity.h"

#include "launcher/dds/error.h"

namespace antsar::dds {

Entity& Entity::operator=(Entity&& o) noexcept {
  if (this != &o) {
    reset();
    h_ = o.h_;
    o.h_ = 0;
  }
  return *this;
}

void Entity::reset() noexcept {
  if (h_ > 0) {
    // DDS_RETCODE_ALREADY_DELETED / BAD_PARAMETER when a parent went first.
    (void)dds_delete(h_);
    h_ = 0;
  }
}

bool Entity::alive() const noexcept {
  if (h_ <= 0) return false;
  dds_domainid_t id = 0;
  return dds_get_domainid(h_, &id) >= 0;
}

dds_entity_t Entity::participant() const {
  return check(dds_get_participant(h_), "dds_get_participant");
}

uint32_t Entity::status_changes() const {
  uint32_t st = 0;
  check(dds_get_status_changes(h_, &st), "dds_get_status_changes");
  return st;
}

uint32_t Entity::take_status(uint32_t mask) const {
  uint32_t st = 0;
  check(dds_take_status(h_, &st, mask), "dds_take_status");
  return st;
}

}  // namespace antsar::dds
