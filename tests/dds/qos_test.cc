// Qos builder semantics and the per-topic presets.
#include <gtest/gtest.h>

#include <utility>

#include "tests/dds/dds_test_util.h"

namespace antsar::dds {
namespace {

TEST(DdsQos, CopyMoveAndReuse) {
  Qos a = Qos().reliable(DDS_MSECS(5)).keep_last(7);
  Qos b = a;  // deep copy
  b.keep_all();
  dds_history_kind_t hk;
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(a.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 7);
  ASSERT_TRUE(dds_qget_history(b.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_ALL);

  Qos c = std::move(a);
  EXPECT_EQ(a.get(), nullptr);
  a.best_effort();  // a moved-from Qos is usable again
  dds_reliability_kind_t rk;
  dds_duration_t blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(a.get(), &rk, &blocking));
  EXPECT_EQ(rk, DDS_RELIABILITY_BEST_EFFORT);
  ASSERT_TRUE(dds_qget_reliability(c.get(), &rk, &blocking));
  EXPECT_EQ(rk, DDS_RELIABILITY_RELIABLE);
  EXPECT_EQ(blocking, DDS_MSECS(5));
  EXPECT_EQ(to_duration(std::chrono::milliseconds(3)), DDS_MSECS(3));
}

TEST(DdsQos, Presets) {
  dds_liveliness_kind_t lk;
  dds_duration_t lease = 0;
  bool autodispose = true;
  const Qos st = TopicTraits<antsar_AgentStatus>::qos();
  ASSERT_TRUE(dds_qget_liveliness(st.get(), &lk, &lease));
  EXPECT_EQ(lk, DDS_LIVELINESS_AUTOMATIC);
  EXPECT_EQ(lease, DDS_SECS(1));
  ASSERT_TRUE(dds_qget_writer_data_lifecycle(st.get(), &autodispose));
  EXPECT_FALSE(autodispose);
  dds_durability_kind_t dk;
  ASSERT_TRUE(dds_qget_durability(st.get(), &dk));
  EXPECT_EQ(dk, DDS_DURABILITY_TRANSIENT_LOCAL);

  const Qos ph = topic_qos::pheromone();
  dds_history_kind_t hk;
  int32_t depth;
  ASSERT_TRUE(dds_qget_history(ph.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_ALL);
  dds_ignorelocal_kind_t ik;
  ASSERT_TRUE(dds_qget_ignorelocal(ph.get(), &ik));
  EXPECT_EQ(ik, DDS_IGNORELOCAL_PARTICIPANT);

  const Qos ts = TopicTraits<antsar_Move>::qos();
  ASSERT_TRUE(dds_qget_history(ts.get(), &hk, &depth));
  EXPECT_EQ(hk, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 4);
  dds_reliability_kind_t rk;
  dds_duration_t blocking;
  ASSERT_TRUE(dds_qget_reliability(ts.get(), &rk, &blocking));
  EXPECT_EQ(rk, DDS_RELIABILITY_RELIABLE);

  EXPECT_STREQ(TopicTraits<antsar_Move>::name(), "antsar_Move");
  EXPECT_EQ(TopicTraits<antsar_RunResult>::descriptor(), &antsar_RunResult_desc);
}

}  // namespace
}  // namespace antsar::dds
