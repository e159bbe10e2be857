// antsar::dds: a thin RAII wrapper over the Cyclone DDS 0.10 C API.
//
//   Error            exception carrying a DDS_RETCODE_*          (error.h)
//   Entity           move-only owner of a handle                 (entity.h)
//   Qos              chainable QoS builder                       (qos.h)
//   config_xml()     the project's loopback-only configuration   (config.h)
//   Domain, Participant                                          (participant.h)
//   Topic<T>, Writer<T>, Reader<T>, SampleInfo, InstanceState    (endpoint.h)
//   WaitSet, ReadCondition, GuardCondition                       (waitset.h)
//   TopicTraits / QoS / sequence helpers for the antsar topics   (topics.h,
//                                                    includes the generated header)
//
// Outside idl/, include this header (and "idl/topics.h" for the topic
// types), never <dds/dds.h> directly.
#pragma once

#include "idl/config.h"
#include "idl/endpoint.h"
#include "idl/entity.h"
#include "idl/error.h"
#include "idl/participant.h"
#include "idl/qos.h"
#include "idl/waitset.h"
