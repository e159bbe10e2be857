// antsar::dds::Domain and Participant.
#pragma once

#include <dds/dds.h>

#include <optional>
#include <string>

#include "launcher/dds/config.h"
#include "launcher/dds/entity.h"
#include "launcher/dds/qos.h"

namespace antsar::dds {

// A Cyclone domain instance of this process created with an explicit
// configuration (dds_create_domain), so that participants created in it
// never fall back to CYCLONEDDS_URI / the default interface. One Domain per
// domain id per process: creating a second one for the same id throws
// Error(DDS_RETCODE_PRECONDITION_NOT_MET). Deleting it deletes all
// participants in it.
class Domain : public Entity {
 public:
  explicit Domain(dds_domainid_t id, const std::string& xml = config_xml());
  dds_domainid_t id() const noexcept { return id_; }

  // Make the whole domain instance deaf and/or mute for reset_after
  // (DDS_INFINITY: until changed again). For fault injection.
  void set_deafmute(bool deaf, bool mute, dds_duration_t reset_after = DDS_INFINITY);

 private:
  dds_domainid_t id_;
};

class Participant : public Entity {
 public:
  // A participant in a Domain this process created.
  explicit Participant(const Domain& domain, const Qos* qos = nullptr);
  // A participant that creates, and owns, its own Domain with this config
  // (the usual case: one participant per process). Throws if this process
  // already has a domain with that id (then use the Domain constructor).
  explicit Participant(dds_domainid_t id, const std::string& xml = config_xml(),
                       const Qos* qos = nullptr);
  Participant(Participant&&) noexcept = default;
  Participant& operator=(Participant&&) noexcept;
  ~Participant();

  dds_domainid_t domain_id() const;
  // dds_assert_liveliness (for MANUAL_BY_PARTICIPANT writers).
  void assert_liveliness();

 private:
  std::optional<Domain> owned_domain_;
};

}  // namespace antsar::dds
