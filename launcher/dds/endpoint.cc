#include "launcher/dds/endpoint.h"

#include <cstring>

#include <algorithm>
#include <thread>

namespace antsar::dds {

const char* to_string(InstanceState s) noexcept {
  switch (s) {
    case InstanceState::kAlive: return "ALIVE";
    case InstanceState::kDisposed: return "NOT_ALIVE_DISPOSED";
    case InstanceState::kNoWriters: return "NOT_ALIVE_NO_WRITERS";
  }
  return "?";
}

SampleInfo to_sample_info(const dds_sample_info_t& i) noexcept {
  SampleInfo s;
  s.valid = i.valid_data;
  switch (i.instance_state) {
    case DDS_IST_ALIVE: s.instance_state = InstanceState::kAlive; break;
    case DDS_IST_NOT_ALIVE_DISPOSED: s.instance_state = InstanceState::kDisposed; break;
    case DDS_IST_NOT_ALIVE_NO_WRITERS: s.instance_state = InstanceState::kNoWriters; break;
  }
  s.not_read = i.sample_state == DDS_SST_NOT_READ;
  s.new_instance = i.view_state == DDS_VST_NEW;
  s.source_timestamp = i.source_timestamp;
  s.instance = i.instance_handle;
  s.publication = i.publication_handle;
  return s;
}

namespace detail {

dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                          const std::string& name, const Qos* qos) {
  if (name.empty()) throw Error(DDS_RETCODE_BAD_PARAMETER, "create_topic: no topic name");
  return check(dds_create_topic(participant, desc, name.c_str(), qos ? qos->get() : nullptr,
                                nullptr),
               ("dds_create_topic " + name).c_str());
}

dds_entity_t create_writer(dds_entity_t parent, dds_entity_t topic, const Qos* qos) {
  return check(dds_create_writer(parent, topic, qos ? qos->get() : nullptr, nullptr),
               "dds_create_writer");
}

dds_entity_t create_reader(dds_entity_t parent, dds_entity_t topic, const Qos* qos) {
  return check(dds_create_reader(parent, topic, qos ? qos->get() : nullptr, nullptr),
               "dds_create_reader");
}

MatchedStatus publication_matched(dds_entity_t writer) {
  dds_publication_matched_status_t st{};
  check(dds_get_publication_matched_status(writer, &st), "dds_get_publication_matched_status");
  return {st.current_count, st.total_count};
}

std::optional<Publication> matched_publication(dds_entity_t reader, dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* e = dds_get_matched_publication_data(reader, writer);
  if (!e) return std::nullopt;
  Publication p;
  static_assert(sizeof(e->participant_key.v) == 16);
  std::memcpy(p.participant.data(), e->participant_key.v, 16);
  uint32_t n = 0;
  char** names = nullptr;
  if (e->qos && dds_qget_partition(e->qos, &n, &names)) {
    for (uint32_t i = 0; i < n; ++i) {
      p.partitions.emplace_back(names[i]);
      dds_free(names[i]);
    }
    dds_free(names);
  }
  dds_builtintopic_free_endpoint(e);
  return p;
}

std::vector<dds_instance_handle_t> matched_publications(dds_entity_t reader) {
  std::vector<dds_instance_handle_t> h(64);
  while (true) {
    const dds_return_t n = check(dds_get_matched_publications(reader, h.data(), h.size()), "dds_get_matched_publications");
    if (static_cast<size_t>(n) <= h.size()) {
      h.resize(static_cast<size_t>(n));
      return h;
    }
    h.resize(static_cast<size_t>(n));  // more than room: ask again with enough
  }
}

MatchedStatus subscription_matched(dds_entity_t reader) {
  dds_subscription_matched_status_t st{};
  check(dds_get_subscription_matched_status(reader, &st), "dds_get_subscription_matched_status");
  return {st.current_count, st.total_count};
}

LivelinessStatus liveliness_changed(dds_entity_t reader) {
  dds_liveliness_changed_status_t st{};
  check(dds_get_liveliness_changed_status(reader, &st), "dds_get_liveliness_changed_status");
  return {st.alive_count, st.not_alive_count, st.alive_count_change, st.not_alive_count_change,
          st.last_publication_handle};
}

bool wait_matched(dds_entity_t e, bool writer, uint32_t n,
                  std::chrono::steady_clock::time_point deadline) {
  // Polling (1 ms growing to 10 ms) rather than a status condition, so the
  // entity's status mask stays the caller's business.
  auto pause = std::chrono::milliseconds(1);
  for (;;) {
    const MatchedStatus m = writer ? publication_matched(e) : subscription_matched(e);
    if (m.current >= n) return true;
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(pause, deadline - now));
    pause = std::min(pause * 2, std::chrono::milliseconds(10));
  }
}

}  // namespace detail
}  // namespace antsar::dds
