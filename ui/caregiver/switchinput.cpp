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

bool SwitchInput::handleKey(int key)
{
    const bool enter = key == Qt::Key_Return || key == Qt::Key_Enter;
    switch (m_mode) {
    case SwitchMode::Keyboard:
        if (enter || key == Qt::Key_Space) {
            emit activate();
        } else if (key == Qt::Key_Right || key == Qt::Key_Down) {
            emit chooseNext();
        } else if (key == Qt::Key_Left || key == Qt::Key_Up) {
            emit choosePrevious();
        } else {
            return false;
        }
        return true;
    case SwitchMode::OneSwitchScan:
        if (!enter && key != Qt::Key_Space)
            return false;
        emit activate();
        if (m_scanTimer.isActive())
            m_scanTimer.start(); // the highlighted bowl stays put a full interval
        return true;
    case SwitchMode::TwoSwitch:
        if (enter) {
            emit activate();
        } else if (key == Qt::Key_Space || key == Qt::Key_Tab) {
            emit chooseNext();
        } else {
            return false;
        }
        return true;
    }
    return false;
}

} // namespace spoonbot
