#pragma once
// Safety module: whatever the host sends, a commanded angle stays inside the joint's
// angle limits and moves at most maxVelocity · servo period per tick.

#include "protocol/messages.h"

#include <stdint.h>

namespace fw {

//! `angleCdeg` clamped to [minAngle, maxAngle] [0.01 deg]; sets `clamped` when it changed.
int16_t safety_clampAngle(const proto::JointConfig &config, int16_t angleCdeg, bool &clamped);

//! Largest change of one joint per servo period [0.01 deg] (rounded down, ≥ 1 for
//! configurations that pass checkJointConfig).
int16_t safety_maxStepCdeg(const proto::JointConfig &config);

//! One tick from `currentCdeg` toward `targetCdeg` (already clamped), limited to
//! safety_maxStepCdeg [0.01 deg]; sets `limited` when the step was cut.
int16_t safety_step(const proto::JointConfig &config, int16_t currentCdeg, int16_t targetCdeg,
                    bool &limited);

} // namespace fw
