#pragma once
// A line of text that tells the user what just happened, in plain words, with the exact
// technical message behind a Details button (and in the tooltip). No fixed accessible name:
// a screen reader reads the text itself and hears each new message.

#include <QWidget>

class QLabel;
class QToolButton;

namespace spoonbot {

class MessageLine : public QWidget
{
    Q_OBJECT

public:
    //! `context` ("Teach message") is the accessible description, read after the text.
    explicit MessageLine(const QString &context, QWidget *parent = nullptr);

    //! Shows `text` (red and bold if `problem`); `details` behind the Details button.
    void say(const QString &text, bool problem = false, const QString &details = {});
    void clear();

    QLabel *textLabel() const { return m_text; }
    QLabel *detailsLabel() const { return m_details; }
    QToolButton *detailsButton() const { return m_detailsButton; }

private:
    QLabel *m_text = nullptr;
    QToolButton *m_detailsButton = nullptr;
    QLabel *m_details = nullptr;
};

} // namespace spoonbot
