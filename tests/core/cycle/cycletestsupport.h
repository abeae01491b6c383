#pragma once
// Helpers shared by the feeding-cycle tests: the example poses file and one phase's metrics.

#include "cycle/planmetrics.h"
#include "cycle/posesfile.h"

#include <QtGlobal>

namespace spoonbot::test {

//! resources/poses/example-poses.json (SPOONBOT_SOURCE_DIR is set by the test's CMake).
inline PosesFile examplePoses()
{
    const Result<PosesFile> file = loadPosesFile(QStringLiteral(SPOONBOT_SOURCE_DIR "/resources/poses/example-poses.json"));
    if (!file)
        qFatal("%s", file.error().message.c_str());
    return *file;
}

//! The metrics of the phase called `name`, or nullptr.
inline const PhaseMetrics *phase(const PlanMetrics &m, const char *name)
{
    for (const PhaseMetrics &p : m.phases) {
        if (p.phase == name)
            return &p;
    }
    return nullptr;
}

} // namespace spoonbot::test
