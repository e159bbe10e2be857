// CopiedWriter<T>, CopiedReader<T>: a reliable stream with best-effort
// copies beside it, for lockstep samples under packet loss.
//
// A lockstep stage waits for its slowest sample, and a lost reliable sample
// is mended only after a heartbeat, a NACK and a retransmission, each of
// which may be lost in turn. A CopiedWriter with copies = k writes each
// sample on its reliable writer and k - 1 times on a best-effort writer of
// a twin topic (the topic's name + "_copy", the same type, partitions and
// sample checks downstream). A CopiedReader takes from both readers and
// hands each sample on once and in the writer's order, whichever copy came
// first; the reliable stream alone is what the protocol relies on (every
// sample arrives, in order per writer), and a copy can only come first.
//
// Invariant: a CopiedReader hands on the samples of one CopiedWriter in the
// order they were written, each at most once (with a best-effort main
// endpoint, see below: each at most once). For that, the writer stamps
// every write of a sample (reliable and copies alike) with one source
// timestamp that is not a time: the writer's serial in this process times
// 2^32 plus the write's number (1, 2, ...). The reader keeps, per writer
// (its participant and serial), the next number it expects: a reliable
// sample is handed on unless a copy of it was (the reliable stream is in
// order, and may skip what its writer's history dropped); a copy only if
// it is the next one (or the writer's first), and dropped otherwise (its
// reliable sample comes in order). copies = 1: no twin topic or endpoints,
// plain writes, and a reader hands on what it takes.
//
// A stream whose reader asks for what it lacks (the agents' moves and
// batches to the world, which asks for them: launcher/dds/resend.h) may
// have a best-effort main endpoint as well: no heartbeats, ACKNACKs or
// retransmissions, the asks its only repair. Its CopiedReader (told by the
// main endpoint's QoS) hands on each sample at most once in whatever order
// its first copy comes, gaps allowed (CopyOrder with gaps).
//
// A writer still waiting in lockstep may write an earlier sample's copies
// again (again(), the stamp marked with kAgainBit): a reader that lacks
// the sample takes it as that write, one that has it counts an ask
// (asked()) and answers with what it sent last (launcher/dds/resend.h).
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "launcher/dds/endpoint.h"
#include "launcher/dds/qos.h"
#include "launcher/dds/waitset.h"

namespace antsar::dds {

// A serial for a new CopiedWriter, unique in this process (1, 2, ...).
uint32_t next_writer_serial();
inline constexpr int kCopyNumberBits = 32;
// Set in the stamp of a copy written again (CopiedWriter::again): the
// reader tells the writer's asking for something back from a plain copy.
inline constexpr dds_time_t kAgainBit = dds_time_t{1} << (kCopyNumberBits - 1);
inline constexpr uint32_t kMaxWriterSerial = 1u << 20;

// The twin topic's name for a topic of type T.
template <class T>
std::string twin_name() {
  return std::string(TopicTraits<T>::name()) + "_copy";
}

// Whether qos asks for best-effort reliability.
bool best_effort(const Qos& qos);

namespace detail {
// The best-effort side of a CopiedWriter or CopiedReader (E: Writer<T> or
// Reader<T>): the twin topic and endpoint, made by start() with the
// reliable endpoint's QoS made best-effort and volatile.
template <class T, class E>
class Twin {
 public:
  Twin(const Qos& qos, int copies) : qos_(qos), copies_(copies) {}
  // Makes the twin (once, and only for copies > 1); true if it did now.
  template <class P>
  bool start(const P& parent) {
    if (copies_ <= 1 || endpoint_) return false;
    topic_.emplace(parent, twin_name<T>().c_str());
    Qos q = qos_;
    q.best_effort().volatile_durability();
    if constexpr (std::is_same_v<E, Writer<T>>) q.keep_last(1);  // a copy is never sent again
    endpoint_.emplace(parent, *topic_, q);
    return true;
  }
  E* get() { return endpoint_ ? &*endpoint_ : nullptr; }
  const E* get() const { return endpoint_ ? &*endpoint_ : nullptr; }
  int copies() const { return copies_; }

 private:
  Qos qos_;
  int copies_;
  std::optional<Topic<T>> topic_;  // before the endpoint, which goes first
  std::optional<E> endpoint_;
};
}  // namespace detail

template <class T>
class CopiedWriter {
 public:
  // The twin comes with start_copies(): made later than the reliable
  // endpoints, its discovery does not add to theirs.
  template <class P>
  CopiedWriter(const P& parent, const Topic<T>& topic, const Qos& qos, int copies)
      : main_(parent, topic, qos), twin_(qos, copies) {}
  template <class P>
  void start_copies(const P& parent) {
    if (twin_.start(parent)) stamp_ = static_cast<dds_time_t>(next_writer_serial()) << kCopyNumberBits;
  }

  // Returns the write's stamp (0 without copies), for again().
  dds_time_t write(const T& sample) {
    Writer<T>* twin = twin_.get();
    if (!twin) {
      main_.write(sample);
      return 0;
    }
    const dds_time_t ts = ++stamp_;
    if (ts & kAgainBit) throw std::length_error("a copied writer wrote 2^31 - 1 samples");
    main_.write(sample, ts);
    for (int i = 1; i < twin_.copies(); ++i) twin->write(sample, ts);
    return ts;
  }
  // Writes the copies of an earlier write again, best-effort: `sample` must
  // be what the write that returned `stamp` wrote. A reader that lacks it
  // takes them as that write; one that handed it on drops them and counts
  // an ask (CopiedReader::asked): the writer, still waiting, wants what it
  // would have sent back. Without copies (stamp 0) it writes nothing.
  void again(const T& sample, dds_time_t stamp) {
    Writer<T>* twin = twin_.get();
    if (!twin || stamp == 0) return;
    for (int i = 1; i < twin_.copies(); ++i) twin->write(sample, stamp | kAgainBit);
  }
  bool wait_for_readers(uint32_t n, std::chrono::nanoseconds timeout) const {
    return main_.wait_for_readers(n, timeout);
  }
  bool wait_for_acks(std::chrono::nanoseconds timeout) const { return main_.wait_for_acks(timeout); }
  // Whether the twin has matched n readers within timeout (no twin: true).
  bool wait_for_twin_readers(uint32_t n, std::chrono::nanoseconds timeout) const {
    const Writer<T>* twin = twin_.get();
    return !twin || twin->wait_for_readers(n, timeout);
  }
  MatchedStatus matched() const { return main_.matched(); }
  // How many times each sample goes out (1 until start_copies()).
  int copies() const { return twin_.get() ? twin_.copies() : 1; }

 private:
  Writer<T> main_;
  detail::Twin<T, Writer<T>> twin_;
  dds_time_t stamp_ = 0;  // serial << 32 | the last write's number
};

// Per writer (participant, serial), the number of the next sample a
// CopiedReader hands on; decides for each sample taken whether it goes on.
// It follows at most kMaxStreams writers (a hostile participant may make
// up serials): past that, a new writer's reliable samples pass untracked
// and its copies are dropped.
//
// With gaps (a best-effort main endpoint): every sample, main or copy, goes
// on unless one of its number did, in any order; a writer's stream may
// start anywhere, and of the numbers below the highest one it keeps
// kWindow (a sample older than that is dropped: in lockstep a writer has
// at most a tick's samples out, one per agent it hosts).
class CopyOrder {
 public:
  static constexpr size_t kMaxStreams = 4096;
  static constexpr uint32_t kWindow = 64;
  explicit CopyOrder(bool gaps = false) : gaps_(gaps) {}
  bool gaps() const { return gaps_; }
  // A reliable sample of stamp ts: true unless a copy of it went on.
  bool reliable(const std::array<uint8_t, 16>& participant, dds_time_t ts);
  // A copy of stamp ts: true if it is the next one of its writer.
  bool copy(const std::array<uint8_t, 16>& participant, dds_time_t ts);
  // Whether the sample of stamp ts went on already.
  bool had(const std::array<uint8_t, 16>& participant, dds_time_t ts) const;
  uint64_t dropped() const { return dropped_; }

 private:
  struct Key {
    std::array<uint8_t, 16> participant;
    uint32_t serial;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    size_t operator()(const Key& k) const noexcept;
  };
  // next: the number after the last one handed on in order (with gaps,
  // after the highest one); with gaps, bit i of seen: number next - 1 - i
  // went on.
  struct Stream {
    uint32_t next = 0;
    uint64_t seen = 0;
  };
  bool unordered(const std::array<uint8_t, 16>& participant, dds_time_t ts, bool copy);
  bool gaps_;
  std::unordered_map<Key, Stream, Hash> next_;
  uint64_t dropped_ = 0;
};

template <class T>
class CopiedReader {
 public:
  template <class P>
  CopiedReader(const P& parent, const Topic<T>& topic, const Qos& qos, int copies)
      : main_(parent, topic, qos), twin_(qos, copies), order_(copies > 1 && best_effort(qos)) {}
  // Makes the twin reader (see CopiedWriter::start_copies).
  template <class P>
  void start_copies(const P& parent) {
    if (!twin_.start(parent)) return;
    ws_.emplace(parent);
    rc_main_.emplace(main_.handle(), kNotReadAnyState);
    rc_twin_.emplace(twin_.get()->handle(), kNotReadAnyState);
    ws_->attach(*rc_main_, 1);
    ws_->attach(*rc_twin_, 2);
  }
  ~CopiedReader() {
    ws_.reset();
    rc_main_.reset();
    rc_twin_.reset();
  }

  // As Reader::take: f(const T&, const SampleInfo&) once per valid sample,
  // whichever of its copies came first.
  template <class F>
  size_t take(F&& f) {
    Reader<T>* twin = twin_.get();
    if (!twin) return main_.take(f);
    size_t n = main_.take([&](const T& s, const SampleInfo& i) {
      if (pass(main_, i, false)) f(s, i);
    });
    n += twin->take([&](const T& s, const SampleInfo& i) {
      if (pass(*twin, i, true)) f(s, i);
    });
    return n;
  }
  bool wait_until(std::chrono::steady_clock::time_point deadline) {
    if (!twin_.get()) return main_.wait_until(deadline);
    return !ws_->wait_until(deadline).empty();
  }
  // The writer of a sample handed on (from either reader).
  std::optional<Publication> publication(dds_instance_handle_t writer) const {
    if (auto p = main_.publication(writer)) return p;
    if (const Reader<T>* twin = twin_.get()) return twin->publication(writer);
    return std::nullopt;
  }
  std::vector<dds_instance_handle_t> publications() const {
    std::vector<dds_instance_handle_t> v = main_.publications();
    if (const Reader<T>* twin = twin_.get())
      for (dds_instance_handle_t h : twin->publications()) v.push_back(h);
    return v;
  }
  bool wait_for_writers(uint32_t n, std::chrono::nanoseconds timeout) const {
    return main_.wait_for_writers(n, timeout);
  }
  // Whether the twin has matched n writers within timeout (no twin: true).
  bool wait_for_twin_writers(uint32_t n, std::chrono::nanoseconds timeout) const {
    const Reader<T>* twin = twin_.get();
    return !twin || twin->wait_for_writers(n, timeout);
  }
  MatchedStatus matched() const { return main_.matched(); }
  // Samples not handed on: a second copy, one out of order, or a copy
  // whose writer is unknown.
  uint64_t copies_dropped() const { return order_.dropped() + unknown_; }
  // Copies written again (CopiedWriter::again) of samples handed on
  // already: each a writer asking, in lockstep, for what it waits for.
  uint64_t asked() const { return asked_; }

 private:
  // A main sample whose writer is gone is handed on (as without copies);
  // a copy of one is not (its main sample is).
  bool pass(const Reader<T>& r, const SampleInfo& i, bool twin) {
    auto it = participant_.find(i.publication);
    if (it == participant_.end()) {
      const std::optional<Publication> p = r.publication(i.publication);
      if (!p) {
        if (twin) ++unknown_;
        return !twin;
      }
      it = participant_.emplace(i.publication, p->participant).first;
    }
    if (!twin) return order_.reliable(it->second, i.source_timestamp);
    const dds_time_t ts = i.source_timestamp & ~kAgainBit;
    const bool again = i.source_timestamp != ts;
    const bool next = order_.copy(it->second, ts);
    // An ask counts once, whichever of its copies comes (they come within
    // microseconds; the writer asks the same again after 0.4 ms at the
    // soonest, Resend), and not at all when one of them went on (it
    // brought what was lost).
    if (again && (next || order_.had(it->second, ts))) {
      const auto now = std::chrono::steady_clock::now();
      const bool sibling = i.source_timestamp == last_ask_ && now - last_ask_at_ <= std::chrono::microseconds(150);
      if (!next && !sibling) ++asked_;
      last_ask_ = i.source_timestamp;
      last_ask_at_ = now;
    }
    return next;
  }

  Reader<T> main_;
  detail::Twin<T, Reader<T>> twin_;
  std::optional<ReadCondition> rc_main_, rc_twin_;
  std::optional<WaitSet> ws_;
  std::unordered_map<dds_instance_handle_t, std::array<uint8_t, 16>> participant_;
  CopyOrder order_;
  uint64_t unknown_ = 0, asked_ = 0;
  dds_time_t last_ask_ = 0;
  std::chrono::steady_clock::time_point last_ask_at_{};
};

}  // namespace antsar::dds
