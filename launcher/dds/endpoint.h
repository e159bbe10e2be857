// antsar::dds::Topic<T>, Writer<T>, Reader<T> over generated C types.
//
// T is an idlc-generated C struct (e.g. antsar_Move); TopicTraits<T>
// (launcher/dds/topics.h for the antsar topics) names its descriptor, its default
// topic name and its default QoS.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstdint>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "launcher/dds/entity.h"
#include "launcher/dds/error.h"
#include "launcher/dds/qos.h"
#include "launcher/dds/waitset.h"

namespace antsar::dds {

// Specialise for each topic type (see launcher/dds/topics.h):
//   static constexpr bool defined = true;
//   static const dds_topic_descriptor_t* descriptor();
//   static const char* name();   // default topic name
//   static Qos qos();            // default reader/writer QoS
template <class T>
struct TopicTraits {
  static constexpr bool defined = false;
};

enum class InstanceState : uint8_t {
  kAlive,      // has live writers
  kDisposed,   // NOT_ALIVE_DISPOSED: a writer disposed it
  kNoWriters,  // NOT_ALIVE_NO_WRITERS: every writer is gone (unregistered,
               // deleted, lost liveliness or its process died)
};
const char* to_string(InstanceState s) noexcept;

// What Cyclone says about one sample (a subset of dds_sample_info_t).
struct SampleInfo {
  bool valid = false;  // false: an instance-state change; only key fields are set
  InstanceState instance_state = InstanceState::kAlive;
  bool not_read = true;  // first time this sample is seen (read/take)
  bool new_instance = false;  // view state NEW
  dds_time_t source_timestamp = 0;  // ns since epoch, the writer's clock
  dds_instance_handle_t instance = 0;
  dds_instance_handle_t publication = 0;  // the writer's handle
};
SampleInfo to_sample_info(const dds_sample_info_t& i) noexcept;

struct MatchedStatus {
  uint32_t current = 0;  // matched right now
  uint32_t total = 0;    // ever matched
};
// A writer a reader has matched, as discovery described it.
struct Publication {
  std::vector<std::string> partitions;
  std::array<uint8_t, 16> participant{};  // its participant's GUID
};

struct LivelinessStatus {
  uint32_t alive = 0;      // writers currently alive
  uint32_t not_alive = 0;  // matched writers that lost liveliness
  int32_t alive_change = 0;
  int32_t not_alive_change = 0;
  dds_instance_handle_t last_publication = 0;
};

namespace detail {
dds_entity_t create_topic(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                          const std::string& name, const Qos* qos);
dds_entity_t create_writer(dds_entity_t participant_or_publisher, dds_entity_t topic,
                           const Qos* qos);
dds_entity_t create_reader(dds_entity_t participant_or_subscriber, dds_entity_t topic,
                           const Qos* qos);
MatchedStatus publication_matched(dds_entity_t writer);
MatchedStatus subscription_matched(dds_entity_t reader);
LivelinessStatus liveliness_changed(dds_entity_t reader);
std::optional<Publication> matched_publication(dds_entity_t reader, dds_instance_handle_t writer);
std::vector<dds_instance_handle_t> matched_publications(dds_entity_t reader);
// Polls get_matched until current >= n or the deadline passes.
bool wait_matched(dds_entity_t e, bool writer, uint32_t n,
                  std::chrono::steady_clock::time_point deadline);

template <class T>
const Qos* default_qos(const Qos* given, std::optional<Qos>& storage) {
  if (given) return given;
  if constexpr (TopicTraits<T>::defined) {
    storage.emplace(TopicTraits<T>::qos());
    return &*storage;
  }
  return nullptr;
}
template <class T>
const char* default_name() {
  if constexpr (TopicTraits<T>::defined) return TopicTraits<T>::name();
  return nullptr;
}

// Returns a loan when it goes out of scope (also on exceptions).
struct Loan {
  dds_entity_t reader;
  void** buf;
  int32_t n;
  ~Loan() {
    if (n > 0) (void)dds_return_loan(reader, buf, n);
  }
};
}  // namespace detail

template <class T>
class Topic : public Entity {
 public:
  // Topic named TopicTraits<T>::name() unless name is given. Several topic
  // entities of one name may exist in a participant (e.g. one per reader
  // with its own filter).
  template <class P>
  explicit Topic(const P& participant, const char* name = detail::default_name<T>(),
                 const Qos* qos = nullptr)
      : Entity(detail::create_topic(participant.handle(), TopicTraits<T>::descriptor(),
                                    name ? name : "", qos)) {}
  Topic(Topic&&) noexcept = default;
  Topic& operator=(Topic&& o) noexcept {
    if (this != &o) {
      reset();
      Entity::operator=(std::move(o));
      filter_ = std::move(o.filter_);
    }
    return *this;
  }
  ~Topic() { reset(); }  // the topic goes before the filter it calls

  // Reader-side content filter: samples for which keep(sample) is false
  // never enter the caches of readers created on THIS topic entity
  // afterwards (remote data has crossed the network already). Set it
  // before creating the reader, and don't change it while data flows
  // (Cyclone topic filters are not thread-safe); keep() itself runs on
  // Cyclone's receive threads. An empty function removes the filter.
  void set_filter(std::function<bool(const T&)> keep) {
    auto f = keep ? std::make_unique<std::function<bool(const T&)>>(std::move(keep)) : nullptr;
    check(dds_set_topic_filter_and_arg(h_, f ? &Topic::trampoline : nullptr, f.get()),
          "dds_set_topic_filter_and_arg");
    filter_ = std::move(f);
  }

 private:
  static bool trampoline(const void* sample, void* arg) {
    return (*static_cast<std::function<bool(const T&)>*>(arg))(*static_cast<const T*>(sample));
  }
  std::unique_ptr<std::function<bool(const T&)>> filter_;
};

template <class T>
class Writer : public Entity {
 public:
  // parent: a Participant (or publisher). qos: nullptr = TopicTraits<T>::qos().
  template <class P>
  Writer(const P& parent, const Topic<T>& topic, const Qos* qos = nullptr) {
    std::optional<Qos> q;
    h_ = detail::create_writer(parent.handle(), topic.handle(), detail::default_qos<T>(qos, q));
  }
  template <class P>
  Writer(const P& parent, const Topic<T>& topic, const Qos& qos)
      : Writer(parent, topic, &qos) {}

  // Serialises the sample now: the caller's memory (sequence buffers that
  // borrow std::vector storage, see topics.h) can be released right after.
  void write(const T& sample) { check(dds_write(h_, &sample), "dds_write"); }
  void write(const T& sample, dds_time_t source_ts) {
    check(dds_write_ts(h_, &sample, source_ts), "dds_write_ts");
  }
  void write_dispose(const T& sample) { check(dds_writedispose(h_, &sample), "dds_writedispose"); }
  // For keyed topics: the instance named by sample's key fields.
  void dispose(const T& key) { check(dds_dispose(h_, &key), "dds_dispose"); }
  void unregister(const T& key) { check(dds_unregister_instance(h_, &key), "dds_unregister_instance"); }

  MatchedStatus matched() const { return detail::publication_matched(h_); }
  // Wait until at least n readers are matched (true) or timeout (false).
  bool wait_for_readers(uint32_t n, std::chrono::nanoseconds timeout) const {
    return detail::wait_matched(h_, true, n, std::chrono::steady_clock::now() + timeout);
  }
  // Wait until every matched reliable reader acknowledged all data.
  bool wait_for_acks(std::chrono::nanoseconds timeout) const {
    const dds_return_t rc = dds_wait_for_acks(h_, to_duration(timeout));
    if (rc == DDS_RETCODE_TIMEOUT) return false;
    check(rc, "dds_wait_for_acks");
    return true;
  }
  // For MANUAL_BY_* liveliness.
  void assert_liveliness() { check(dds_assert_liveliness(h_), "dds_assert_liveliness"); }
};

template <class T>
class Reader : public Entity {
 public:
  static constexpr int32_t kBatch = 64;

  template <class P>
  Reader(const P& parent, const Topic<T>& topic, const Qos* qos = nullptr) {
    std::optional<Qos> q;
    h_ = detail::create_reader(parent.handle(), topic.handle(), detail::default_qos<T>(qos, q));
  }
  template <class P>
  Reader(const P& parent, const Topic<T>& topic, const Qos& qos)
      : Reader(parent, topic, &qos) {}
  Reader(Reader&&) noexcept = default;
  Reader& operator=(Reader&& o) noexcept {
    if (this != &o) {
      ws_.reset();
      rc_.reset();
      Entity::operator=(std::move(o));
      rc_ = std::move(o.rc_);
      ws_ = std::move(o.ws_);
    }
    return *this;
  }
  ~Reader() {
    ws_.reset();
    rc_.reset();
  }

  // The matched writer of handle SampleInfo::publication (nothing if it is
  // no longer matched, or never was).
  std::optional<Publication> publication(dds_instance_handle_t writer) const {
    return detail::matched_publication(h_, writer);
  }
  // The handles of every writer matched now.
  std::vector<dds_instance_handle_t> publications() const { return detail::matched_publications(h_); }

  // Takes everything available (loaned, returned before take() returns)
  // and calls f(const T&, const SampleInfo&) for each VALID sample.
  // Returns the number of samples taken, valid or not. The T& is only
  // valid during the call: copy what you keep.
  template <class F>
  size_t take(F&& f) {
    return visit(true, false, DDS_ANY_STATE, f);
  }
  // Same, but also for invalid samples (instance-state changes such as
  // NOT_ALIVE_NO_WRITERS: then only T's key fields are meaningful).
  template <class F>
  size_t take_all(F&& f) {
    return visit(true, true, DDS_ANY_STATE, f);
  }
  // Non-destructive: samples stay in the reader (and are marked read).
  // mask: e.g. DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE | DDS_ANY_INSTANCE_STATE.
  template <class F>
  size_t read_all(F&& f, uint32_t mask = DDS_ANY_STATE) {
    return visit(false, true, mask, f);
  }

  // Blocks until the reader holds a not-yet-read sample (data or an
  // instance-state change) or the deadline passes; true if there is one.
  // The first call creates the reader's own waitset: don't make it from
  // two threads at once (Cyclone calls themselves are thread-safe).
  bool wait_until(std::chrono::steady_clock::time_point deadline) {
    if (!ws_) {
      rc_.emplace(h_, kNotReadAnyState);
      ws_.emplace(h_);
      ws_->attach(*rc_, 1);
    }
    return !ws_->wait_until(deadline).empty();
  }
  bool wait_for(std::chrono::nanoseconds timeout) {
    return wait_until(std::chrono::steady_clock::now() + timeout);
  }

  // The instance handle for the key fields of key (0 if the reader does
  // not know the instance).
  dds_instance_handle_t lookup(const T& key) const { return dds_lookup_instance(h_, &key); }
  // The state of the instance named by key's key fields as the reader
  // holds it, or nullopt when the reader holds no sample of it (never
  // seen, or every sample taken). Marks the peeked sample read.
  std::optional<InstanceState> instance_state(const T& key) {
    const dds_instance_handle_t ih = lookup(key);
    if (ih == DDS_HANDLE_NIL) return std::nullopt;
    void* buf[1] = {nullptr};
    dds_sample_info_t info[1];
    const int32_t n = dds_read_instance_mask(h_, buf, info, 1, 1, ih, DDS_ANY_STATE);
    if (n == DDS_RETCODE_PRECONDITION_NOT_MET || n == DDS_RETCODE_BAD_PARAMETER) return std::nullopt;
    check(n, "dds_read_instance_mask");
    detail::Loan loan{h_, buf, n};
    if (n == 0) return std::nullopt;
    return to_sample_info(info[0]).instance_state;
  }

  MatchedStatus matched() const { return detail::subscription_matched(h_); }
  bool wait_for_writers(uint32_t n, std::chrono::nanoseconds timeout) const {
    return detail::wait_matched(h_, false, n, std::chrono::steady_clock::now() + timeout);
  }
  // Liveliness of the matched writers (DDS_LIVELINESS_CHANGED_STATUS);
  // reading it resets the *_change counters.
  LivelinessStatus liveliness() const { return detail::liveliness_changed(h_); }

 private:
  template <class F>
  size_t visit(bool take, bool include_invalid, uint32_t mask, F& f) {
    size_t total = 0;
    for (;;) {
      void* buf[kBatch] = {nullptr};
      dds_sample_info_t info[kBatch];
      const int32_t n = take ? dds_take_mask(h_, buf, info, kBatch, kBatch, mask)
                             : dds_read_mask(h_, buf, info, kBatch, kBatch, mask);
      check(n, take ? "dds_take_mask" : "dds_read_mask");
      detail::Loan loan{h_, buf, n};
      for (int32_t i = 0; i < n; ++i)
        if (info[i].valid_data || include_invalid)
          f(*static_cast<const T*>(buf[i]), to_sample_info(info[i]));
      total += static_cast<size_t>(n);
      if (n < kBatch || !take) break;
    }
    return total;
  }

  std::optional<ReadCondition> rc_;
  std::optional<WaitSet> ws_;
};

}  // namespace antsar::dds
