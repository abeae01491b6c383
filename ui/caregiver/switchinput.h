#pragma once
// How the person or caregiver drives the Feed screen: keyboard/touch, one switch (the bowls
// are scanned automatically; pressing the switch feeds the highlighted one) or two switches
// (one chooses the next bowl, the other feeds). Translates keys into these actions; the
// screen skips bowls that are not taught.

#include <QObject>
#include <QTimer>

namespace spoonbot {

enum class SwitchMode { Keyboard, OneSwitchScan, TwoSwitch };

//! Time each bowl stays highlighted while scanning [ms].
inline constexpr int kScanIntervalMs = 1500;

class SwitchInput : public QObject
{
    Q_OBJECT

public:
    explicit SwitchInput(QObject *parent = nullptr);

    void setMode(SwitchMode mode);
    SwitchMode mode() const { return m_mode; }
    //! Scanning runs only while a bowl can be chosen (the arm is idle).
    void setScanning(bool allowed);
    bool scanning() const { return m_scanTimer.isActive(); }

    enum class Action { None, Activate, Next, Previous };
    //! What `key` means in the current mode (the table below).
    Action actionFor(int key) const;
    //! Handles a key; true if it was one of the mode's keys.
    //!   Keyboard: Space/Enter = activate, Left/Up = previous bowl, Right/Down = next bowl.
    //!   One switch: Space/Enter = activate (the scan chooses).
    //!   Two switches: Space/Tab = next bowl, Enter = activate.
    bool handleKey(int key);

signals:
    void chooseNext();
    void choosePrevious();
    //! The screen's primary action: Feed, Done or Continue.
    void activate();

private:
    SwitchMode m_mode = SwitchMode::Keyboard;
    bool m_scanAllowed = false;
    QTimer m_scanTimer;
};

} // namespace spoonbot
