// antsar::dds::Qos: a value-semantics builder over dds_qos_t.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace antsar::dds {

// Nanoseconds for Cyclone from any std::chrono duration (negative or
// huge values map to DDS_INFINITY).
template <class Rep, class Period>
constexpr dds_duration_t to_duration(std::chrono::duration<Rep, Period> d) {
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(d).count();
  return ns < 0 ? DDS_INFINITY : static_cast<dds_duration_t>(ns);
}

// Chainable, copyable QoS:
//   Qos().reliable().keep_last(4).transient_local()
// An unset policy keeps Cyclone's default (reliable for writers,
// best-effort for readers, keep_last 1, volatile, automatic liveliness
// with infinite lease, no deadline).
class Qos {
 public:
  Qos();
  Qos(const Qos& o);
  Qos& operator=(const Qos& o);
  Qos(Qos&& o) noexcept;
  Qos& operator=(Qos&& o) noexcept;
  ~Qos();

  // Reliability. max_blocking: how long a write may block on a full history.
  Qos& reliable(dds_duration_t max_blocking = DDS_MSECS(100));
  Qos& best_effort();
  // History.
  Qos& keep_last(int32_t depth);
  Qos& keep_all();
  // Durability.
  Qos& volatile_durability();
  Qos& transient_local();
  // Liveliness: AUTOMATIC with this lease (a writer's offered lease must be
  // <= a reader's requested lease to match).
  Qos& liveliness_automatic(dds_duration_t lease);
  Qos& liveliness_manual_by_participant(dds_duration_t lease);
  // Deadline; deadline_off() is the infinite default, set explicitly.
  Qos& deadline(dds_duration_t period);
  Qos& deadline_off() { return deadline(DDS_INFINITY); }
  // Don't receive what this participant (or process) writes itself.
  Qos& ignore_local_participant();
  Qos& ignore_local_process();
  // Resource limits (DDS_LENGTH_UNLIMITED = -1).
  Qos& resource_limits(int32_t max_samples, int32_t max_instances, int32_t max_per_instance);
  // A single partition name (fixed for the entity's life: Cyclone cannot
  // change it on a live entity).
  Qos& partition(const std::string& name);
  // Several (a reader of "p*" and "relay"); names may hold * and ?.
  Qos& partitions(const std::vector<std::string>& names);
  // Writer: dispose instances when unregistered (DDS default true).
  Qos& autodispose(bool on);
  // Destination order by source timestamp instead of reception.
  Qos& by_source_timestamp();
  // Entity name (shows in traces).
  Qos& name(const std::string& n);

  // The underlying QoS (nullptr only for a moved-from Qos: Cyclone's
  // defaults).
  const dds_qos_t* get() const noexcept { return q_; }
  dds_qos_t* get() noexcept { return q_; }

 private:
  dds_qos_t* q();  // q_, recreated if moved from
  dds_qos_t* q_;
};

}  // namespace antsar::dds
