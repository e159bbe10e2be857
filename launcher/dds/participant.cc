#include "launcher/dds/participant.h"

#include "launcher/dds/error.h"

namespace antsar::dds {

Domain::Domain(dds_domainid_t id, const std::string& xml)
    : Entity(check(dds_create_domain(id, xml.c_str()), "dds_create_domain")), id_(id) {}

void Domain::set_deafmute(bool deaf, bool mute, dds_duration_t reset_after) {
  check(dds_domain_set_deafmute(h_, deaf, mute, reset_after), "dds_domain_set_deafmute");
}

Participant::Participant(const Domain& domain, const Qos* qos)
    : Entity(check(dds_create_participant(domain.id(), qos ? qos->get() : nullptr, nullptr),
                   "dds_create_participant")) {}

Participant::Participant(dds_domainid_t id, const std::string& xml, const Qos* qos)
    : owned_domain_(std::in_place, id, xml) {
  h_ = check(dds_create_participant(id, qos ? qos->get() : nullptr, nullptr),
             "dds_create_participant");
}

Participant& Participant::operator=(Participant&& o) noexcept {
  if (this != &o) {
    reset();
    owned_domain_.reset();
    Entity::operator=(std::move(o));
    owned_domain_ = std::move(o.owned_domain_);
    o.owned_domain_.reset();
  }
  return *this;
}

Participant::~Participant() {
  reset();               // the participant (and its children) first,
  owned_domain_.reset();  // then the domain it owns, if any
}

dds_domainid_t Participant::domain_id() const {
  dds_domainid_t id = 0;
  check(dds_get_domainid(h_, &id), "dds_get_domainid");
  return id;
}

void Participant::assert_liveliness() {
  check(dds_assert_liveliness(h_), "dds_assert_liveliness");
}

}  // namespace antsar::dds
