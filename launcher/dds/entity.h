// antsar::dds::Entity: move-only owner of one Cyclone entity handle.
#pragma once

#include <dds/dds.h>

#include <cstdint>

namespace antsar::dds {

// Owns a dds_entity_t and dds_delete()s it on destruction. Deleting a
// parent (participant, domain) deletes all its children inside Cyclone;
// a child wrapper destroyed afterwards just gets "already deleted" back
// and ignores it, so destruction order never matters.
class Entity {
 public:
  Entity() noexcept = default;
  explicit Entity(dds_entity_t handle) noexcept : h_(handle > 0 ? handle : 0) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& o) noexcept : h_(o.h_) { o.h_ = 0; }
  Entity& operator=(Entity&& o) noexcept;
  ~Entity() { reset(); }

  dds_entity_t handle() const noexcept { return h_; }
  explicit operator bool() const noexcept { return h_ > 0; }

  // Deletes the entity (and its children) now; tolerates already-deleted.
  void reset() noexcept;
  // Gives up ownership without deleting.
  dds_entity_t release() noexcept {
    dds_entity_t h = h_;
    h_ = 0;
    return h;
  }

  // True while the handle still names a live entity (false after the
  // entity or one of its ancestors was deleted).
  bool alive() const noexcept;

  // The participant this entity belongs to (throws if deleted).
  dds_entity_t participant() const;

  // dds_get_status_changes / dds_read_status / dds_take_status.
  uint32_t status_changes() const;
  uint32_t take_status(uint32_t mask) const;

 protected:
  dds_entity_t h_ = 0;
};

}  // namespace antsar::dds
