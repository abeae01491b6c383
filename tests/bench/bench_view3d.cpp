#include "bench_view3d.h"

#include "robot/robotconfig.h"
#include "view3d/armscene.h"
#include "view3d/armview3d.h"
#include "view3d/armviewport.h"

#include <QApplication>
#include <QImage>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

using namespace spoonbot;

namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFrames = 400;        //!< timed frames
constexpr int kWarmupFrames = 20;   //!< untimed (font and glyph caches)
constexpr int kWidthPx = 800;
constexpr int kHeightPx = 600;
constexpr double kPlanS = 6.0;      //!< [s] the move shown

double percentile(std::vector<double> values, double fraction)
{
    std::sort(values.begin(), values.end());
    const auto at = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
    return values[at];
}

} // namespace

void benchView3d()
{
    // Widgets need an application; the bench is a console program, so make an offscreen one.
    std::unique_ptr<QApplication> app;
    static int argc = 1;
    static char name[] = "spoonbot-bench";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        app = std::make_unique<QApplication>(argc, argv);
    }

    const RobotModel model = defaultRobotModel();
    ArmView3D view(model);
    view.viewport()->resize(kWidthPx, kHeightPx);
    JointVector start;
    start << -12.5, 120.0, 0.5, 0.5, -101.0; // Table III
    JointVector goal;
    goal << 0.5, 76.0, -69.0, -6.0, 0.5;
    const ArmSceneBuilder builder(model);
    std::vector<Eigen::Vector3d> bowls;
    for (double yawDeg : {60.0, 80.0, 100.0, 120.0}) {
        JointVector q;
        q << yawDeg, 20.0, 70.0, 0.0, -90.0;
        bowls.push_back(builder.tipMm(q));
    }
    view.setMarkers(bowls, builder.tipMm(goal));
    const auto sampler = [&](double tS) { return JointVector(start + (tS / kPlanS) * (goal - start)); };
    view.setPlan(kPlanS, sampler);

    QImage image(kWidthPx, kHeightPx, QImage::Format_ARGB32_Premultiplied);
    std::vector<double> frameMs;
    frameMs.reserve(kFrames);
    for (int i = 0; i < kWarmupFrames + kFrames; ++i) {
        // A new pose every frame, as during playback or live telemetry.
        view.viewport()->setPose(sampler(kPlanS * (i % 100) / 100.0));
        const Clock::time_point t0 = Clock::now();
        view.viewport()->renderTo(image);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        if (i >= kWarmupFrames)
            frameMs.push_back(ms);
    }
    std::printf("3D view (%dx%d, arm + 2 ghosts + 4 bowls + mouth + 200-point path)\n", kWidthPx, kHeightPx);
    std::printf("  frame (scene + paint)        median %6.2f ms  p99 %6.2f ms  worst %6.2f ms  (%d frames)\n",
                percentile(frameMs, 0.5), percentile(frameMs, 0.99), percentile(frameMs, 1.0), kFrames);
}
