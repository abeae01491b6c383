#include "teach/profilebar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>

namespace spoonbot {

using session::UserProfile;

ProfileBar::ProfileBar(session::AppContext &context, QWidget *parent)
    : QWidget(parent)
    , m_context(context)
{
    m_combo = new QComboBox(this);
    m_combo->setAccessibleName(tr("User profile"));
    m_combo->setMinimumWidth(220);
    auto *row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    auto *label = new QLabel(tr("User profile:"), this);
    label->setBuddy(m_combo);
    row->addWidget(label);
    row->addWidget(m_combo, 1);
    const struct
    {
        QString text, accessible;
        void (ProfileBar::*action)();
    } buttons[] = {
        {tr("New…"), tr("New profile"), &ProfileBar::create},
        {tr("Rename…"), tr("Rename profile"), &ProfileBar::rename},
        {tr("Duplicate…"), tr("Duplicate profile"), &ProfileBar::duplicate},
        {tr("Delete…"), tr("Delete profile"), &ProfileBar::remove},
    };
    for (const auto &b : buttons) {
        auto *button = new QPushButton(b.text, this);
        button->setAccessibleName(b.accessible);
        button->setMinimumHeight(40);
        row->addWidget(button);
        connect(button, &QPushButton::clicked, this, b.action);
    }
    connect(m_combo, &QComboBox::textActivated, this, &ProfileBar::choose);
}

void ProfileBar::reload(const QString &select)
{
    const QStringList names = m_context.profiles().names();
    {
        QSignalBlocker blocker(m_combo);
        m_combo->clear();
        m_combo->addItems(names);
    }
    const QString chosen = names.contains(select) ? select : (names.isEmpty() ? QString() : names.front());
    if (chosen.isEmpty()) {
        m_context.session().setProfile(std::nullopt);
        emit message(tr("No user profile yet: press New… to create one."), false);
        return;
    }
    choose(chosen);
}

void ProfileBar::choose(const QString &name)
{
    m_combo->setCurrentText(name);
    Result<UserProfile> profile = m_context.profiles().load(name);
    if (!profile) {
        m_context.session().setProfile(std::nullopt);
        emit message(tr("Profile \"%1\" could not be read, so it was not used and the file was kept as it is: %2")
                         .arg(name, QString::fromStdString(profile.error().message)),
                     true);
        return;
    }
    m_context.session().setProfile(*profile);
    emit message(tr("Profile \"%1\" is in use.").arg(name), false);
}

void ProfileBar::create()
{
    const QString name = QInputDialog::getText(this, tr("New profile"), tr("Name of the person:"));
    if (name.isEmpty())
        return;
    if (Result<UserProfile> p = m_context.profiles().create(name); !p) {
        emit message(QString::fromStdString(p.error().message), true);
        return;
    }
    reload(name);
}

void ProfileBar::rename()
{
    const QString from = m_combo->currentText();
    const QString to = QInputDialog::getText(this, tr("Rename profile"), tr("New name:"), QLineEdit::Normal, from);
    if (from.isEmpty() || to.isEmpty() || to == from)
        return;
    if (VoidResult s = m_context.profiles().rename(from, to); !s) {
        emit message(QString::fromStdString(s.error().message), true);
        return;
    }
    reload(to);
}

void ProfileBar::duplicate()
{
    const QString from = m_combo->currentText();
    const QString to = QInputDialog::getText(this, tr("Duplicate profile"), tr("Name of the copy:"), QLineEdit::Normal,
                                             tr("%1 (copy)").arg(from));
    if (from.isEmpty() || to.isEmpty())
        return;
    if (Result<UserProfile> p = m_context.profiles().duplicate(from, to); !p) {
        emit message(QString::fromStdString(p.error().message), true);
        return;
    }
    reload(to);
}

void ProfileBar::remove()
{
    const QString name = m_combo->currentText();
    if (name.isEmpty())
        return;
    const auto answer = QMessageBox::question(
        this, tr("Delete profile"),
        tr("Delete the profile \"%1\" and all its taught poses? This cannot be undone.").arg(name),
        QMessageBox::Yes | QMessageBox::No, QMessageBox::No);
    if (answer != QMessageBox::Yes)
        return;
    if (VoidResult s = m_context.profiles().remove(name); !s) {
        emit message(QString::fromStdString(s.error().message), true);
        return;
    }
    reload();
}

} // namespace spoonbot
