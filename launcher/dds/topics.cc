#include "launcher/dds/topics.h"

namespace antsar::dds::topic_qos {

Qos move() { return Qos().reliable(DDS_SECS(1)).keep_last(4).volatile_durability(); }

Qos pheromone() {
  return Qos().reliable(DDS_SECS(1)).keep_all().volatile_durability().ignore_local_participant();
}

Qos agent_status(dds_duration_t lease) {
  // autodispose off: a writer that goes (or loses liveliness) leaves its
  // instance NOT_ALIVE_NO_WRITERS; with the DDS default it would be
  // NOT_ALIVE_DISPOSED.
  return Qos()
      .reliable(DDS_SECS(1))
      .keep_last(1)
      .transient_local()
      .liveliness_automatic(lease)
      .autodispose(false);
}

Qos run_result() { return Qos().reliable(DDS_SECS(1)).keep_last(1).transient_local(); }

Qos setup() { return Qos().reliable(DDS_SECS(1)).keep_last(1).transient_local(); }

Qos tick() { return Qos().reliable(DDS_SECS(1)).keep_last(8).transient_local(); }

Qos orders() { return Qos().reliable(DDS_SECS(1)).keep_last(8).volatile_durability(); }

Qos delivery() { return Qos().reliable(DDS_SECS(1)).keep_last(8).volatile_durability(); }

Qos home_reports() { return Qos().reliable(DDS_SECS(1)).keep_last(4).transient_local(); }

Qos lockstep_reader(Qos writers) { return writers.keep_all(); }

Qos agent_report() { return Qos().reliable(DDS_SECS(1)).keep_last(1).transient_local(); }

Qos rejoin() { return Qos().reliable(DDS_SECS(1)).keep_last(1).transient_local(); }

Qos relay_checkpoint() { return Qos().reliable(DDS_SECS(1)).keep_last(1).transient_local(); }

}  // namespace antsar::dds::topic_qos
