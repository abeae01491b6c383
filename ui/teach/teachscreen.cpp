#include "teach/teachscreen.h"

#include "kinematics/fksolverdh.h"
#include "messageline.h"
#include "plainwords.h"
#include "session/teachmath.h"
#include "teach/jogpanel.h"
#include "teach/profilebar.h"
#include "view3d/armview3d.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace spoonbot {

using session::SessionState;
using session::UserProfile;

namespace {

QPushButton *button(const QString &text, const QString &accessible, QWidget *parent)
{
    auto *b = new QPushButton(text, parent);
    b->setAccessibleName(accessible);
    b->setMinimumHeight(40);
    return b;
}

} // namespace

TeachScreen::TeachScreen(session::AppContext &context, QWidget *parent)
    : QWidget(parent)
    , m_context(context)
{
    const RobotModel &model = context.config().model();
    session::FeedingSession &fs = context.session();
    // A held jog steps on only while the arm takes teach moves and none is queued.
    m_jog = new JogPanel(model,
                         session::HoldJog::Hooks{{},
                                                 [&fs] {
                                                     const SessionState st = fs.state();
                                                     return !fs.moveQueued()
                                                            && (st == SessionState::Ready || st == SessionState::Moving);
                                                 },
                                                 [&fs] { fs.dropQueuedMove(); }},
                         this);
    m_view = new ArmView3D(model, this);
    m_view->setMinimumSize(360, 220);
    m_message = new MessageLine(tr("Teach message"), this);

    m_profiles = new ProfileBar(context, this);

    // Jogging on the left; the arm, saving and testing on the right, so that the screen
    // fits a 1280 x 800 display.
    auto *left = new QVBoxLayout;
    left->addWidget(m_jog);
    left->addStretch(1);
    auto *right = new QVBoxLayout;
    right->addWidget(m_view, 1);
    right->addWidget(buildSaveBox());
    right->addWidget(buildMoveBox());
    auto *columns = new QHBoxLayout;
    columns->addLayout(left, 1);
    columns->addLayout(right, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(m_profiles);
    layout->addWidget(m_message); // on top: on a small screen the page scrolls, the message must not
    layout->addLayout(columns, 1);

    session::FeedingSession &s = context.session();
    connect(m_jog, &JogPanel::targetChanged, this, [this](const JointVector &target) {
        // A move that starts answers the last message: it is no longer news.
        if (VoidResult st = m_context.session().moveTo(target); !st)
            refused(tr("The arm cannot move now."), st.error());
        else
            m_message->clear();
    });
    connect(m_jog, &JogPanel::jogRefused, this, [this](const QString &text, const QString &details) {
        say(text, true, details);
    });
    connect(&s, &session::FeedingSession::stateChanged, this, [this](SessionState state) {
        if (state == SessionState::Ready)
            m_jog->setPose(m_context.session().holdingDeg());
    });
    connect(&context.link(), &link::RobotLink::telemetry, this,
            [this] { m_view->setPose(m_context.session().livePoseDeg()); });
    connect(&s, &session::FeedingSession::profileChanged, this, &TeachScreen::showMarkers);
    connect(&context.config(), &RobotConfigStore::modelChanged, this, [this] {
        m_jog->setModel(m_context.config().model());
        m_view->setModel(m_context.config().model());
    });
    connect(m_profiles, &ProfileBar::message, this, [this](const QString &text, bool problem) { say(text, problem); });
    m_profiles->reload();
}

void TeachScreen::chooseProfile(const QString &name) { m_profiles->choose(name); }

QComboBox *TeachScreen::profileCombo() const { return m_profiles->combo(); }

QLabel *TeachScreen::messageLabel() const { return m_message->textLabel(); }

QWidget *TeachScreen::buildSaveBox()
{
    auto *box = new QGroupBox(tr("Save this pose"), this);
    m_saveHome = button(tr("Save as Home"), tr("Save as home"), box);
    m_saveMouth = button(tr("Save as Mouth"), tr("Save as mouth"), box);
    m_saveBowl = button(tr("Save as Bowl"), tr("Save as bowl"), box);
    m_saveRest = button(tr("Save as Rest"), tr("Save as rest"), box);
    m_saveRest->setToolTip(tr("Where Rest parks the arm during a meal, away from the face (else at Home)"));
    m_bowl = new QSpinBox(box);
    m_bowl->setAccessibleName(tr("Bowl number"));
    m_bowl->setRange(1, session::kBowlCount);
    m_bowl->setPrefix(tr("Bowl "));
    m_dip = new QDoubleSpinBox(box);
    m_dip->setAccessibleName(tr("Dip depth in millimetres"));
    m_dip->setRange(0.0, 80.0);
    m_dip->setValue(20.0);
    m_dip->setSuffix(tr(" mm deep"));
    m_scoop = new QDoubleSpinBox(box);
    m_scoop->setAccessibleName(tr("Scoop length in millimetres"));
    m_scoop->setRange(0.0, 60.0);
    m_scoop->setValue(15.0);
    m_scoop->setSuffix(tr(" mm scoop"));
    for (QAbstractSpinBox *spin : std::initializer_list<QAbstractSpinBox *>{m_bowl, m_dip, m_scoop})
        spin->setMinimumHeight(36);
    auto *grid = new QGridLayout(box);
    grid->addWidget(m_saveHome, 0, 0);
    grid->addWidget(m_saveMouth, 0, 1);
    grid->addWidget(m_bowl, 1, 0);
    grid->addWidget(m_dip, 1, 1);
    grid->addWidget(m_scoop, 1, 2);
    grid->addWidget(m_saveBowl, 0, 2);
    grid->addWidget(m_saveRest, 2, 0);
    connect(m_saveHome, &QPushButton::clicked, this, [this] { savePose(Slot::Home); });
    connect(m_saveMouth, &QPushButton::clicked, this, [this] { savePose(Slot::Mouth); });
    connect(m_saveBowl, &QPushButton::clicked, this, [this] { savePose(Slot::Bowl); });
    connect(m_saveRest, &QPushButton::clicked, this, [this] { savePose(Slot::Rest); });
    return box;
}

QWidget *TeachScreen::buildMoveBox()
{
    auto *box = new QGroupBox(tr("Test: move to a saved pose"), this);
    // Two rows of three: one row of six made the screen wider than a 1024 px display.
    auto *grid = new QGridLayout(box);
    int count = 0;
    const auto add = [&](const QString &name, std::function<std::optional<JointVector>(const UserProfile &)> pose) {
        QPushButton *b = button(name, tr("Move to %1").arg(name), box);
        grid->addWidget(b, count / 3, count % 3);
        ++count;
        connect(b, &QPushButton::clicked, this, [this, name, pose] {
            const std::optional<UserProfile> &p = m_context.session().profile();
            moveTo(p ? pose(*p) : std::nullopt, name);
        });
    };
    add(tr("Home"), [](const UserProfile &p) { return p.homeDeg; });
    for (int b = 0; b < session::kBowlCount; ++b)
        add(tr("Bowl %1").arg(b + 1), [b](const UserProfile &p) { return p.bowls[static_cast<std::size_t>(b)].above.jointsDeg; });
    add(tr("Mouth"), [](const UserProfile &p) { return p.mouthDeg; });
    add(tr("Rest"), [](const UserProfile &p) { return p.restDeg; });
    return box;
}

bool TeachScreen::savePose(Slot slot)
{
    const std::optional<UserProfile> &current = m_context.session().profile();
    if (!current) {
        say(tr("Choose or create a user profile first."), true);
        return false;
    }
    UserProfile candidate = *current;
    const JointVector pose = m_jog->pose();
    QString what;
    switch (slot) {
    case Slot::Home: candidate.homeDeg = pose; what = tr("home"); break;
    case Slot::Mouth: candidate.mouthDeg = pose; what = tr("mouth"); break;
    case Slot::Rest: candidate.restDeg = pose; what = tr("rest"); break;
    case Slot::Bowl: {
        BowlPose &bowl = candidate.bowls[static_cast<std::size_t>(m_bowl->value() - 1)];
        bowl.above.jointsDeg = pose;
        bowl.dipDepthMm = m_dip->value();
        bowl.scoopLengthMm = m_scoop->value();
        what = tr("bowl %1").arg(m_bowl->value());
        break;
    }
    }
    if (VoidResult valid = session::validateProfile(m_context.config().model(), candidate); !valid) {
        say(tr("Not saved as %1: the pose does not work for feeding. See Details.").arg(what), true,
            QString::fromStdString(valid.error().message));
        return false;
    }
    if (VoidResult saved = m_context.profiles().save(candidate); !saved) {
        // The session keeps the profile as it is on disk.
        say(tr("The %1 pose was not saved: %2. The previous poses are kept.").arg(what, plainSaveReason(saved.error())),
            true, QString::fromStdString(saved.error().message));
        return false;
    }
    m_context.session().setProfile(candidate);
    say(tr("Saved as %1.").arg(what));
    return true;
}

void TeachScreen::moveTo(const std::optional<JointVector> &poseDeg, const QString &name)
{
    if (!poseDeg) {
        say(tr("%1 is not taught yet.").arg(name), true);
        return;
    }
    m_jog->setPose(*poseDeg);
    if (VoidResult s = m_context.session().moveTo(*poseDeg); !s)
        refused(tr("Cannot move to %1.").arg(name), s.error());
    else
        m_message->clear();
}

void TeachScreen::showMarkers()
{
    const std::optional<UserProfile> &p = m_context.session().profile();
    const FkSolverDh fk(m_context.config().model());
    std::vector<Eigen::Vector3d> bowls;
    std::optional<Eigen::Vector3d> mouth;
    if (p) {
        for (const BowlPose &b : p->bowls) {
            if (b.above.jointsDeg)
                bowls.push_back(fk.jntToSpoon(*b.above.jointsDeg).tipMm);
        }
        if (p->mouthDeg)
            mouth = fk.jntToSpoon(*p->mouthDeg).tipMm;
    }
    m_view->setMarkers(bowls, mouth);
}

void TeachScreen::say(const QString &text, bool problem, const QString &details)
{
    m_message->say(text, problem, details);
}

void TeachScreen::refused(const QString &what, const Error &error)
{
    const QString details = QString::fromStdString(error.message);
    if (m_context.session().state() != SessionState::Ready)
        say(tr("%1 %2").arg(what, details), true); // the session's reason is plain words already
    else
        say(tr("%1 %2").arg(what, plainMoveError(error)), true, details);
}

} // namespace spoonbot
