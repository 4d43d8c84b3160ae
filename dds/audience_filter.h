// The addressing filter of the states topic (docs/dds-runtime.md, Neighbour-scoped traffic).
// Every StateBundle names its audience, the agents that must receive it (common/protocol/
// audience.h); a process's reader passes only bundles whose audience includes one of the agents
// it hosts. The filter's parameters (the hosted block) never change during a run, so a writer
// that filters on the reader's behalf never works from stale parameters: what a reader gets
// depends only on the bundle, never on discovery timing.
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

namespace corca::dds {

inline constexpr const char* kAudienceFilterClass = "CORCA_AUDIENCE";

// Registers the filter class with the participant; every corca participant does this, so the
// writers evaluate the readers' filters before sending (writer-side filtering).
void registerAudienceFilter(eprosima::fastdds::dds::DomainParticipant& participant);

// The expression and parameters for a reader hosting agents first .. first + count - 1.
inline constexpr const char* kAudienceExpression = "audience intersects block";

}  // namespace corca::dds
