#pragma once
// Teaching: choose or manage the user profile, jog the arm (joints or spoon), save the pose
// as Home, Bowl N (with dip depth and scoop length), Mouth or Rest after validation, and move to
// any saved pose. A 3D view shows the live arm and the taught poses.

#include "session/appcontext.h"

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace spoonbot {

class ArmView3D;
class JogPanel;
class MessageLine;
class ProfileBar;

class TeachScreen : public QWidget
{
    Q_OBJECT

public:
    explicit TeachScreen(session::AppContext &context, QWidget *parent = nullptr);

    //! Makes `name` the current profile (loads it; a file that does not parse is reported).
    void chooseProfile(const QString &name);

    JogPanel *jogPanel() const { return m_jog; }
    QComboBox *profileCombo() const;
    QLabel *messageLabel() const;
    MessageLine *messageLine() const { return m_message; }
    ArmView3D *armView() const { return m_view; }
    QPushButton *saveHomeButton() const { return m_saveHome; }
    QPushButton *saveBowlButton() const { return m_saveBowl; }
    QPushButton *saveMouthButton() const { return m_saveMouth; }
    QSpinBox *bowlSpin() const { return m_bowl; }
    QDoubleSpinBox *dipSpin() const { return m_dip; }

    enum class Slot { Home, Bowl, Mouth, Rest };
    //! Validates the current jog pose as `slot` and saves the profile; false with a message if not.
    bool savePose(Slot slot);

private:
    QWidget *buildSaveBox();
    QWidget *buildMoveBox();
    void moveTo(const std::optional<JointVector> &poseDeg, const QString &name);
    void showMarkers();
    void say(const QString &text, bool problem = false, const QString &details = {});
    //! Says why the session refused a move: its own words while the arm is busy, else plain words.
    void refused(const QString &what, const Error &error);

    session::AppContext &m_context;
    ProfileBar *m_profiles = nullptr;
    JogPanel *m_jog = nullptr;
    ArmView3D *m_view = nullptr;
    QSpinBox *m_bowl = nullptr;
    QDoubleSpinBox *m_dip = nullptr;
    QDoubleSpinBox *m_scoop = nullptr;
    QPushButton *m_saveHome = nullptr;
    QPushButton *m_saveBowl = nullptr;
    QPushButton *m_saveMouth = nullptr;
    QPushButton *m_saveRest = nullptr;
    MessageLine *m_message = nullptr;
};

} // namespace spoonbot
