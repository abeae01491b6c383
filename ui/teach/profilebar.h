#pragma once
// The teach screen's user-profile row: choose a profile (loading it into the session; a
// file that does not parse is reported and kept) and create, rename, duplicate or delete
// one (delete asks first). Says what happened through message().

#include "session/appcontext.h"

#include <QWidget>

class QComboBox;

namespace spoonbot {

class ProfileBar : public QWidget
{
    Q_OBJECT

public:
    explicit ProfileBar(session::AppContext &context, QWidget *parent = nullptr);

    //! Makes `name` the current profile (loads it; a file that does not parse is reported).
    void choose(const QString &name);
    //! Lists the profiles again and chooses `select`, or the first one.
    void reload(const QString &select = {});

    QComboBox *combo() const { return m_combo; }

signals:
    void message(const QString &text, bool problem);

private:
    void create();
    void rename();
    void duplicate();
    void remove();

    session::AppContext &m_context;
    QComboBox *m_combo = nullptr;
};

} // namespace spoonbot
