#pragma once

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QObject>
#include <QProgressDialog>
#include <QTimer>

#include <functional>

/// Helpers shared by the window's test suites.
namespace guitest {

/// Answers modal dialogs as they appear, as a technician would: each one that shows (but a
/// progress dialog) is handed to `answer` (which clicks, types or closes), polling every 20 ms.
class DialogAnswerer : public QObject
{
public:
    explicit DialogAnswerer(std::function<void(QWidget*)> answer) : m_answer(std::move(answer))
    {
        connect(&m_timer, &QTimer::timeout, this, [this] {
            QWidget* w = QApplication::activeModalWidget();
            // Each dialog once (a new one at the same address is a new one); a progress dialog
            // is the window's own business, not a question.
            if (!w || !w->isVisible() || w->property("guitestAnswered").toBool() ||
                qobject_cast<QProgressDialog*>(w))
                return;
            w->setProperty("guitestAnswered", true);
            ++m_answered;
            m_answer(w);
        });
        m_timer.start(20);
    }
    int answered() const { return m_answered; }

private:
    std::function<void(QWidget*)> m_answer;
    QTimer m_timer;
    int m_answered = 0;
};

/// The button of a dialog with this object name or text; nullptr when there is none.
inline QAbstractButton* button(QWidget* dialog, const QString& nameOrText)
{
    for (QAbstractButton* b : dialog->findChildren<QAbstractButton*>()) {
        if (b->objectName() == nameOrText || b->text().remove('&') == nameOrText)
            return b;
    }
    return nullptr;
}

/// Clicks the button of a dialog with this object name or text; without one, accepts it (an
/// information box's OK).
inline void answer(QWidget* dialog, const QString& nameOrText)
{
    if (QAbstractButton* b = button(dialog, nameOrText))
        b->click();
    else if (auto* d = qobject_cast<QDialog*>(dialog))
        d->accept();
}

} // namespace guitest
