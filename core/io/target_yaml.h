// The manifest's `target:` mapping (docs/formats.md), read and written for dataset_manifest.cpp.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/status.h"
#include "domain/target.h"

namespace ringcal {

// Reads `target:` into *target (its keys' defaults where absent; `type` defaults to ring).
// Unknown keys go to *warnings. False with the reason, naming the key, in *why and its kind in
// *code (kNotFound for a missing key, kBadValue otherwise); the values are not checked against
// each other here (TargetSpec::Check does that).
bool ParseTarget(const YAML::Node& node, TargetSpec* target, std::vector<std::string>* warnings,
                 std::string* why, StatusCode* code);

// Writes the mapping's value: the keys of the target's type only.
void EmitTarget(YAML::Emitter& out, const TargetSpec& target);

}  // namespace ringcal
