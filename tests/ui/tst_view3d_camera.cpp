// The 3D view's widget-free parts: camera projection round trips, orbit/pan/zoom, and the
// scene built from forward kinematics.

#include "common/paperposes.h"
#include "common/testmain.h"

#include "kinematics/fksolverdh.h"
#include "robot/robotconfig.h"
#include "view3d/armscene.h"
#include "view3d/orbitcamera.h"

#include <QtTest/QtTest>

#include <random>

using namespace spoonbot;

namespace {

OrbitCamera makeCamera(const Eigen::Vector3d &target, double distanceMm, double yawDeg, double pitchDeg)
{
    OrbitCamera camera;
    camera.setViewport(800, 600);
    camera.setView(target, distanceMm, yawDeg, pitchDeg);
    return camera;
}

JointVector randomPose(const RobotModel &model, std::mt19937 &rng)
{
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) {
        const JointLimits &l = model.limits[static_cast<std::size_t>(i)];
        q[i] = std::uniform_real_distribution<double>(l.minDeg, l.maxDeg)(rng);
    }
    return q;
}

} // namespace

class TestView3dCamera : public QObject
{
    Q_OBJECT

private slots:
    void targetProjectsToCentre_data();
    void targetProjectsToCentre();
    void projectUnprojectRoundTrips();
    void basisIsOrthonormalWithUpAbove();
    void knownPointProjectsExactly();
    void panKeepsThePointUnderTheMouse();
    void zoomAndPitchAreClamped();
    void orbitKeepsDistanceAndTarget();
    void sceneArmFollowsForwardKinematics();
    void floorIsBelowEveryReachablePoint();
    void sceneHasGhostsMarkersAndWholePath();
};

void TestView3dCamera::targetProjectsToCentre_data()
{
    QTest::addColumn<double>("yawDeg");
    QTest::addColumn<double>("pitchDeg");
    QTest::newRow("front") << 0.0 << 0.0;
    QTest::newRow("front-left above") << -35.0 << 22.0;
    QTest::newRow("behind below") << 170.0 << -40.0;
    QTest::newRow("nearly top") << 90.0 << 89.0;
}

void TestView3dCamera::targetProjectsToCentre()
{
    QFETCH(double, yawDeg);
    QFETCH(double, pitchDeg);
    const OrbitCamera camera = makeCamera({10.0, -20.0, -170.0}, 900.0, yawDeg, pitchDeg);
    const ScreenPoint s = camera.project(camera.targetMm());
    QCOMPARE_LE(std::abs(s.xPx - 400.0), 1e-9);
    QCOMPARE_LE(std::abs(s.yPx - 300.0), 1e-9);
    QCOMPARE_LE(std::abs(s.depthMm - 900.0), 1e-9);
    QCOMPARE_LE(std::abs((camera.eyeMm() - camera.targetMm()).norm() - 900.0), 1e-9);
}

void TestView3dCamera::projectUnprojectRoundTrips()
{
    std::mt19937 rng(spoonbot::test::propertySeed());
    std::uniform_real_distribution<double> angle(-180.0, 180.0);
    std::uniform_real_distribution<double> pitch(-85.0, 85.0);
    std::uniform_real_distribution<double> coord(-400.0, 400.0);
    for (int c = 0; c < spoonbot::test::propertyCases(); ++c) {
        const OrbitCamera camera = makeCamera({coord(rng), coord(rng), coord(rng)}, 1500.0, angle(rng), pitch(rng));
        const Eigen::Vector3d world(coord(rng), coord(rng), coord(rng)); // all within 700 mm: in front
        const ScreenPoint s = camera.project(world);
        QVERIFY(s.depthMm > OrbitCamera::kNearMm);
        const Eigen::Vector3d back = camera.unproject(s);
        QVERIFY2((back - world).norm() < 1e-8, qPrintable(QString("case %1: error %2 mm").arg(c).arg((back - world).norm())));
    }
}

void TestView3dCamera::basisIsOrthonormalWithUpAbove()
{
    const OrbitCamera camera = makeCamera(Eigen::Vector3d::Zero(), 1000.0, 123.0, 60.0);
    QCOMPARE_LE(std::abs(camera.right().dot(camera.up())), 1e-12);
    QCOMPARE_LE(std::abs(camera.right().dot(camera.forward())), 1e-12);
    QCOMPARE_LE(std::abs(camera.up().dot(camera.forward())), 1e-12);
    // Right-handed: right x up points back at the viewer.
    QCOMPARE_LE(std::abs(camera.right().cross(camera.up()).dot(camera.forward()) + 1.0), 1e-12);
    QVERIFY(camera.up().z() > 0.0);
    QCOMPARE_LE(std::abs(camera.right().z()), 1e-12); // the horizon stays level
}

void TestView3dCamera::knownPointProjectsExactly()
{
    // Camera on +x looking at the origin, 60 deg vertical field: focal = 300 / tan(30 deg) px.
    OrbitCamera camera = makeCamera(Eigen::Vector3d::Zero(), 1000.0, 0.0, 0.0);
    camera.setFieldOfViewDeg(60.0);
    const double focalPx = 300.0 / std::tan(degToRad(30.0));
    // Looking along -x, +y is to the right and +z up; the point is 500 mm nearer than the target.
    const ScreenPoint s = camera.project({500.0, 100.0, 50.0});
    QCOMPARE_LE(std::abs(s.depthMm - 500.0), 1e-9);
    QCOMPARE_LE(std::abs(s.xPx - (400.0 + focalPx * 100.0 / 500.0)), 1e-9);
    QCOMPARE_LE(std::abs(s.yPx - (300.0 - focalPx * 50.0 / 500.0)), 1e-9);
}

void TestView3dCamera::panKeepsThePointUnderTheMouse()
{
    OrbitCamera camera = makeCamera({0.0, 0.0, -150.0}, 1200.0, -35.0, 22.0);
    const Eigen::Vector3d grabbed = camera.targetMm();
    camera.pan(40.0, -25.0);
    const ScreenPoint s = camera.project(grabbed);
    QCOMPARE_LE(std::abs(s.xPx - 440.0), 1e-9);
    QCOMPARE_LE(std::abs(s.yPx - 275.0), 1e-9);
    QCOMPARE_LE(std::abs(camera.distanceMm() - 1200.0), 1e-12);
}

void TestView3dCamera::zoomAndPitchAreClamped()
{
    OrbitCamera camera = makeCamera(Eigen::Vector3d::Zero(), 1000.0, 0.0, 0.0);
    camera.zoom(1.0);
    QCOMPARE_LE(std::abs(camera.distanceMm() - 880.0), 1e-9);
    camera.zoom(-2.0);
    QCOMPARE_LE(std::abs(camera.distanceMm() - 1000.0 / 0.88), 1e-9);
    camera.zoom(100.0);
    QCOMPARE(camera.distanceMm(), OrbitCamera::kMinDistanceMm);
    camera.zoom(-200.0);
    QCOMPARE(camera.distanceMm(), OrbitCamera::kMaxDistanceMm);
    camera.orbit(0.0, 10000.0);
    QCOMPARE(camera.pitchDeg(), OrbitCamera::kMaxPitchDeg);
    camera.orbit(0.0, -10000.0);
    QCOMPARE(camera.pitchDeg(), -OrbitCamera::kMaxPitchDeg);
}

void TestView3dCamera::orbitKeepsDistanceAndTarget()
{
    OrbitCamera camera = makeCamera({5.0, 6.0, -7.0}, 800.0, 10.0, 5.0);
    camera.orbit(50.0, 25.0); // 0.4 deg/px: yaw -20 deg, pitch +10 deg
    QCOMPARE_LE(std::abs(camera.yawDeg() - (-10.0)), 1e-9);
    QCOMPARE_LE(std::abs(camera.pitchDeg() - 15.0), 1e-9);
    QCOMPARE_LE(std::abs((camera.eyeMm() - camera.targetMm()).norm() - 800.0), 1e-9);
    QCOMPARE_LE((camera.targetMm() - Eigen::Vector3d(5.0, 6.0, -7.0)).norm(), 1e-12);
}

void TestView3dCamera::sceneArmFollowsForwardKinematics()
{
    const RobotModel model = defaultRobotModel();
    const ArmSceneBuilder builder(model);
    const FkSolverDh fk(model);
    const JointVector q = spoonbot::test::tableIIIStart();
    SceneInput input;
    input.poseDeg = q;
    const Scene scene = builder.build(input);
    LinkFrames frames;
    fk.jntToFrames(q, frames);
    // Links 1..4 are bars between consecutive frame origins; the spoon tip is FK's tool point.
    std::vector<const SceneShape *> links;
    for (const SceneShape &s : scene.shapes)
        if (s.role == SceneRole::Link)
            links.push_back(&s);
    QCOMPARE(links.size(), std::size_t(4));
    for (std::size_t i = 0; i < links.size(); ++i) {
        QCOMPARE_LE((links[i]->pointsMm[0] - frames[i].translation()).norm(), 1e-9);
        QCOMPARE_LE((links[i]->pointsMm[1] - frames[i + 1].translation()).norm(), 1e-9);
    }
    QCOMPARE_LE((builder.tipMm(q) - fk.jntToCart(q).translation()).norm(), 1e-12);
    const std::vector<Eigen::Vector3d> origins = builder.jointOriginsMm(q);
    QCOMPARE(origins.size(), std::size_t(6));
    QCOMPARE_LE((origins.back() - fk.jntToCart(q).translation()).norm(), 1e-12);
    // Table II: d1 = 50 mm, links 140 + 120 + 100 + 80 mm.
    QCOMPARE(builder.reachMm(), 440.0);
    QCOMPARE(builder.floorZMm(), -390.0);
    QCOMPARE(builder.gridHalfSizeMm(), 450.0);
}

void TestView3dCamera::floorIsBelowEveryReachablePoint()
{
    const RobotModel model = defaultRobotModel();
    const ArmSceneBuilder builder(model);
    std::mt19937 rng(spoonbot::test::propertySeed());
    for (int c = 0; c < spoonbot::test::propertyCases(); ++c) {
        const JointVector q = randomPose(model, rng);
        for (const Eigen::Vector3d &p : builder.jointOriginsMm(q)) {
            QVERIFY(p.z() >= builder.floorZMm() - 1e-9);
            QVERIFY(p.head<2>().cwiseAbs().maxCoeff() <= builder.gridHalfSizeMm());
        }
    }
}

void TestView3dCamera::sceneHasGhostsMarkersAndWholePath()
{
    const RobotModel model = defaultRobotModel();
    const ArmSceneBuilder builder(model);
    SceneInput input;
    input.poseDeg = model.homeDeg;
    input.ghostStartDeg = model.homeDeg;
    input.ghostGoalDeg = JointVector::Constant(10.0);
    input.bowlTipsMm = {{100.0, 0.0, -250.0}, {120.0, 60.0, -250.0}};
    input.mouthTipMm = Eigen::Vector3d(200.0, 0.0, -100.0);
    for (int i = 0; i < 50; ++i)
        input.tipPathMm.emplace_back(i, 0.5 * i, -200.0);
    const Scene scene = builder.build(input);

    const auto count = [&](SceneRole role) {
        return std::count_if(scene.shapes.begin(), scene.shapes.end(), [&](const SceneShape &s) { return s.role == role; });
    };
    // A ghost is a whole arm (4 links, the handle, 5 joints, the spoon bowl), in the ghost layer.
    QCOMPARE(count(SceneRole::GhostStart), 0);
    QCOMPARE(scene.ghosts.size(), std::size_t(22));
    for (std::size_t i = 0; i < scene.ghosts.size(); ++i)
        QCOMPARE(scene.ghosts[i].role, i < 11 ? SceneRole::GhostStart : SceneRole::GhostGoal);
    QCOMPARE(count(SceneRole::Link), 4);
    QCOMPARE(count(SceneRole::Joint), 5);
    QCOMPARE(count(SceneRole::Bowl), 4); // rim and tip dot per bowl
    QCOMPARE(count(SceneRole::Mouth), 1);
    const auto labels = std::count_if(scene.labels.begin(), scene.labels.end(),
                                      [](const SceneLabel &l) { return l.role == SceneRole::Bowl; });
    QCOMPARE(labels, 2);

    // The path pieces cover every point in order, each piece starting where the last ended.
    std::vector<Eigen::Vector3d> joined;
    for (const SceneShape &s : scene.shapes) {
        if (s.role != SceneRole::Path)
            continue;
        if (!joined.empty())
            QCOMPARE_LE((joined.back() - s.pointsMm.front()).norm(), 0.0);
        joined.insert(joined.end(), s.pointsMm.begin() + (joined.empty() ? 0 : 1), s.pointsMm.end());
    }
    QCOMPARE(joined.size(), input.tipPathMm.size());
    for (std::size_t i = 0; i < joined.size(); ++i)
        QCOMPARE_LE((joined[i] - input.tipPathMm[i]).norm(), 0.0);
}

SPOONBOT_TEST_MAIN_CORE(TestView3dCamera)
#include "tst_view3d_camera.moc"
