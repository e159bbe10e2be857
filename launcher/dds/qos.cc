#include "launcher/dds/qos.h"

#include <new>
#include <utility>

namespace antsar::dds {

Qos::Qos() : q_(dds_create_qos()) {
  if (!q_) throw std::bad_alloc();
}

Qos::Qos(const Qos& o) : q_(dds_create_qos()) {
  if (!q_) throw std::bad_alloc();
  if (o.q_) dds_copy_qos(q_, o.q_);
}

Qos& Qos::operator=(const Qos& o) {
  if (this != &o) {
    if (o.q_)
      dds_copy_qos(q(), o.q_);
    else if (q_)
      dds_reset_qos(q_);
  }
  return *this;
}

// A moved-from Qos holds nullptr; setters recreate it (see q()).
Qos::Qos(Qos&& o) noexcept : q_(std::exchange(o.q_, nullptr)) {}

dds_qos_t* Qos::q() {
  if (!q_ && !(q_ = dds_create_qos())) throw std::bad_alloc();
  return q_;
}

Qos& Qos::operator=(Qos&& o) noexcept {
  std::swap(q_, o.q_);
  return *this;
}

Qos::~Qos() {
  if (q_) dds_delete_qos(q_);
}

Qos& Qos::reliable(dds_duration_t max_blocking) {
  dds_qset_reliability(q(), DDS_RELIABILITY_RELIABLE, max_blocking);
  return *this;
}
Qos& Qos::best_effort() {
  dds_qset_reliability(q(), DDS_RELIABILITY_BEST_EFFORT, 0);
  return *this;
}
Qos& Qos::keep_last(int32_t depth) {
  dds_qset_history(q(), DDS_HISTORY_KEEP_LAST, depth);
  return *this;
}
Qos& Qos::keep_all() {
  dds_qset_history(q(), DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  return *this;
}
Qos& Qos::volatile_durability() {
  dds_qset_durability(q(), DDS_DURABILITY_VOLATILE);
  return *this;
}
Qos& Qos::transient_local() {
  dds_qset_durability(q(), DDS_DURABILITY_TRANSIENT_LOCAL);
  return *this;
}
Qos& Qos::liveliness_automatic(dds_duration_t lease) {
  dds_qset_liveliness(q(), DDS_LIVELINESS_AUTOMATIC, lease);
  return *this;
}
Qos& Qos::liveliness_manual_by_participant(dds_duration_t lease) {
  dds_qset_liveliness(q(), DDS_LIVELINESS_MANUAL_BY_PARTICIPANT, lease);
  return *this;
}
Qos& Qos::deadline(dds_duration_t period) {
  dds_qset_deadline(q(), period);
  return *this;
}
Qos& Qos::ignore_local_participant() {
  dds_qset_ignorelocal(q(), DDS_IGNORELOCAL_PARTICIPANT);
  return *this;
}
Qos& Qos::ignore_local_process() {
  dds_qset_ignorelocal(q(), DDS_IGNORELOCAL_PROCESS);
  return *this;
}
Qos& Qos::resource_limits(int32_t max_samples, int32_t max_instances, int32_t max_per_instance) {
  dds_qset_resource_limits(q(), max_samples, max_instances, max_per_instance);
  return *this;
}
Qos& Qos::partition(const std::string& name) {
  dds_qset_partition1(q(), name.c_str());
  return *this;
}
Qos& Qos::partitions(const std::vector<std::string>& names) {
  std::vector<const char*> ps;
  for (const auto& n : names) ps.push_back(n.c_str());
  dds_qset_partition(q(), static_cast<uint32_t>(ps.size()), ps.data());
  return *this;
}
Qos& Qos::autodispose(bool on) {
  dds_qset_writer_data_lifecycle(q(), on);
  return *this;
}
Qos& Qos::by_source_timestamp() {
  dds_qset_destination_order(q(), DDS_DESTINATIONORDER_BY_SOURCE_TIMESTAMP);
  return *this;
}
Qos& Qos::name(const std::string& n) {
  dds_qset_entity_name(q(), n.c_str());
  return *this;
}

}  // namespace antsar::dds
