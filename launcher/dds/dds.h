// antsar::dds: a thin RAII wrapper over the Cyclone DDS 0.10 C API.
//
//   Error            exception carrying a DDS_RETCODE_*          (error.h)
//   Entity           move-only owner of a handle                 (entity.h)
//   Qos              chainable QoS builder                       (qos.h)
//   config_xml()     the project's loopback-only configuration   (config.h)
//   Domain, Participant                                          (participant.h)
//   Topic<T>, Writer<T>, Reader<T>, SampleInfo, InstanceState    (endpoint.h)
//   CopiedWriter<T>, CopiedReader<T>: best-effort copies beside  (copies.h)
//                    a reliable stream, for lockstep under loss
//   Resend           when a waiting stage writes its copies again (resend.h)
//   WaitSet, ReadCondition, GuardCondition                       (waitset.h)
//   TopicTraits / QoS / sequence helpers for the antsar topics   (topics.h,
//                                                    includes the generated header)
//
// Outside idl/, include this header (and "launcher/dds/topics.h" for the topic
// types), never <dds/dds.h> directly.
#pragma once

#include "launcher/dds/config.h"
#include "launcher/dds/copies.h"
#include "launcher/dds/endpoint.h"
#include "launcher/dds/entity.h"
#include "launcher/dds/error.h"
#include "launcher/dds/participant.h"
#include "launcher/dds/qos.h"
#include "launcher/dds/resend.h"
#include "launcher/dds/waitset.h"
