#include "caregiver/switchinput.h"

namespace spoonbot {

SwitchInput::SwitchInput(QObject *parent)
    : QObject(parent)
{
    m_scanTimer.setInterval(kScanIntervalMs);
    connect(&m_scanTimer, &QTimer::timeout, this, &SwitchInput::chooseNext);
}

void SwitchInput::setMode(SwitchMode mode)
{
    m_mode = mode;
    setScanning(m_scanAllowed);
}

void SwitchInput::setScanning(bool allowed)
{
    m_scanAllowed = allowed;
    if (allowed && m_mode == SwitchMode::OneSwitchScan) {
        if (!m_scanTimer.isActive())
            m_scanTimer.start();
    } else {
        m_scanTimer.stop();
    }
}

SwitchInput::Action SwitchInput::actionFor(int key) const
{
    const bool enter = key == Qt::Key_Return || key == Qt::Key_Enter;
    switch (m_mode) {
    case SwitchMode::Keyboard:
        if (enter || key == Qt::Key_Space)
            return Action::Activate;
        if (key == Qt::Key_Right || key == Qt::Key_Down)
            return Action::Next;
        if (key == Qt::Key_Left || key == Qt::Key_Up)
            return Action::Previous;
        return Action::None;
    case SwitchMode::OneSwitchScan: return enter || key == Qt::Key_Space ? Action::Activate : Action::None;
    case SwitchMode::TwoSwitch:
        if (enter)
            return Action::Activate;
        return key == Qt::Key_Space || key == Qt::Key_Tab ? Action::Next : Action::None;
    }
    return Action::None;
}

bool SwitchInput::handleKey(int key)
{
    switch (actionFor(key)) {
    case Action::None: return false;
    case Action::Activate:
        emit activate();
        if (m_mode == SwitchMode::OneSwitchScan && m_scanTimer.isActive())
            m_scanTimer.start(); // the highlighted bowl stays put a full interval
        return true;
    case Action::Next: emit chooseNext(); return true;
    case Action::Previous: emit choosePrevious(); return true;
    }
    return false;
}

} // namespace spoonbot
