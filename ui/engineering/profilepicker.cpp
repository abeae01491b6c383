#include "engineering/profilepicker.h"

#include <QCheckBox>
#include <QGridLayout>
#include <QSignalBlocker>
#include <QSpinBox>

#include <algorithm>

namespace spoonbot {
namespace {

struct Named
{
    const char *name;
    const char *text;
};

const Named kNamed[] = {{"parabolic", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "parabolic (paper)")},
                        {"cubic", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "cubic")},
                        {"quintic", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "quintic")},
                        {"septic", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "septic")},
                        {"nonic", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "nonic")},
                        {"trapezoidal", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "trapezoidal (LSPB)")},
                        {"cycloidal", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "cycloidal")},
                        {"scurve", QT_TRANSLATE_NOOP("spoonbot::ProfilePicker", "S-curve")}};

} // namespace

ProfilePicker::ProfilePicker(QWidget *parent) : QGroupBox(tr("Profiles"), parent)
{
    auto *grid = new QGridLayout(this);
    int index = 0;
    for (const Named &named : kNamed) {
        auto *box = new QCheckBox(tr(named.text), this);
        box->setAccessibleName(tr("Compare %1").arg(tr(named.text)));
        grid->addWidget(box, index / 3, index % 3);
        m_choices.push_back({parseProfile(named.name).value(), box});
        connect(box, &QCheckBox::toggled, this, &ProfilePicker::changed);
        ++index;
    }
    m_polyBox = new QCheckBox(tr("poly:N"), this);
    m_polyBox->setAccessibleName(tr("Compare a polynomial of order N"));
    m_polyOrder = new QSpinBox(this);
    m_polyOrder->setRange(1, kMaxPolynomialOrder);
    m_polyOrder->setValue(11);
    m_polyOrder->setPrefix(tr("N = "));
    m_polyOrder->setAccessibleName(tr("Polynomial order N"));
    grid->addWidget(m_polyBox, index / 3, index % 3);
    grid->addWidget(m_polyOrder, index / 3 + 1, 0);
    connect(m_polyBox, &QCheckBox::toggled, this, &ProfilePicker::changed);
    connect(m_polyOrder, &QSpinBox::valueChanged, this, [this] {
        if (m_polyBox->isChecked())
            emit changed();
    });
}

std::vector<ProfileSpec> ProfilePicker::profiles() const
{
    std::vector<ProfileSpec> chosen;
    for (const Choice &choice : m_choices)
        if (choice.box->isChecked())
            chosen.push_back(choice.profile);
    if (m_polyBox->isChecked()) {
        const ProfileSpec poly{ProfileKind::Polynomial, m_polyOrder->value()};
        if (std::find(chosen.begin(), chosen.end(), poly) == chosen.end())
            chosen.push_back(poly);
    }
    return chosen;
}

void ProfilePicker::setProfiles(const std::vector<ProfileSpec> &profiles)
{
    const QSignalBlocker blockPoly(m_polyBox);
    m_polyBox->setChecked(false);
    for (Choice &choice : m_choices) {
        const QSignalBlocker block(choice.box);
        choice.box->setChecked(std::find(profiles.begin(), profiles.end(), choice.profile) != profiles.end());
    }
    for (const ProfileSpec &profile : profiles) {
        const bool named = std::any_of(m_choices.begin(), m_choices.end(),
                                       [&](const Choice &c) { return c.profile == profile; });
        if (!named && profile.kind == ProfileKind::Polynomial) {
            const QSignalBlocker blockOrder(m_polyOrder);
            m_polyOrder->setValue(profile.order);
            m_polyBox->setChecked(true);
        }
    }
}

} // namespace spoonbot
