#pragma once
// Which profiles to compare: one check box per named profile plus poly:N.

#include "trajectory/profilespec.h"

#include <QGroupBox>

#include <vector>

class QCheckBox;
class QSpinBox;

namespace spoonbot {

class ProfilePicker : public QGroupBox
{
    Q_OBJECT
public:
    explicit ProfilePicker(QWidget *parent = nullptr);

    std::vector<ProfileSpec> profiles() const;
    //! Checks exactly these (a poly:N that is not named sets the poly:N box); no changed().
    void setProfiles(const std::vector<ProfileSpec> &profiles);

signals:
    void changed();

private:
    struct Choice
    {
        ProfileSpec profile;
        QCheckBox *box = nullptr;
    };
    std::vector<Choice> m_choices;
    QCheckBox *m_polyBox = nullptr;
    QSpinBox *m_polyOrder = nullptr;
};

} // namespace spoonbot
