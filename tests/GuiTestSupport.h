#pragma once

#include "MainWindow.h"

#include "calibration/BenchController.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QObject>
#include <QPalette>
#include <QProgressDialog>
#include <QSettings>
#include <QTest>
#include <QTimer>

#include <functional>

/// Helpers shared by the window's test suites.
namespace guitest {

/// How the suites answer "Unsaved work" (the question before a session is put away) unless a
/// test answers it itself: the button's object name ("discard", "save", "cancel"); empty: not
/// answered here. Reset to "discard" by freshSettings().
inline QString& unsavedAnswer()
{
    static QString answer = QStringLiteral("discard");
    return answer;
}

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
                qobject_cast<QProgressDialog*>(w) ||
                (w->objectName() == QLatin1String("unsavedWork") && !unsavedAnswer().isEmpty()))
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

// --- the window, as the program makes it, and the bench jobs the suites start from ----------

inline const QString kHmc =
    QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data/sunsided_set2_full_sphere_hmc5883l_gauss.csv");
inline const QString kPhone =
    QStringLiteral(MAGBENCH_SOURCE_DIR "/tests/data/phone_simorxb_mag_uncal_uT.csv");

/// A dark desktop palette, as the suites check the window against.
inline QPalette darkPalette()
{
    QPalette dark;
    dark.setColor(QPalette::Window, QColor(37, 37, 38));
    dark.setColor(QPalette::Base, QColor(30, 30, 30));
    dark.setColor(QPalette::Text, QColor(220, 220, 220));
    dark.setColor(QPalette::WindowText, QColor(220, 220, 220));
    dark.setColor(QPalette::Mid, QColor(70, 70, 70));
    dark.setColor(QPalette::Button, QColor(50, 50, 52));
    dark.setColor(QPalette::ButtonText, QColor(220, 220, 220));
    dark.setColor(QPalette::Light, QColor(60, 60, 62));
    dark.setColor(QPalette::Midlight, QColor(55, 55, 57));
    dark.setColor(QPalette::Dark, QColor(20, 20, 20));
    dark.setColor(QPalette::AlternateBase, QColor(45, 45, 45));
    dark.setColor(QPalette::Highlight, QColor(42, 130, 218));
    dark.setColor(QPalette::HighlightedText, Qt::white);
    for (QPalette::ColorRole role : {QPalette::WindowText, QPalette::Text, QPalette::ButtonText})
        dark.setColor(QPalette::Disabled, role, QColor(110, 110, 110));
    return dark;
}

/// The questions answered by unsavedAnswer(), and how many.
inline int& unsavedAsked()
{
    static int asked = 0;
    return asked;
}

/// Answers the "Unsaved work" question with unsavedAnswer() and nothing else (every other
/// dialog is the test's to answer), through its real buttons.
inline void answerUnsavedQuestions()
{
    static QTimer* timer = nullptr;
    if (timer)
        return;
    timer = new QTimer(qApp);
    QObject::connect(timer, &QTimer::timeout, [] {
        QWidget* w = QApplication::activeModalWidget();
        if (!w || !w->isVisible() || w->objectName() != QLatin1String("unsavedWork") ||
            w->property("guitestAnswered").toBool() || unsavedAnswer().isEmpty())
            return;
        for (QAbstractButton* b : w->findChildren<QAbstractButton*>()) {
            if (b->objectName() == unsavedAnswer()) {
                w->setProperty("guitestAnswered", true);
                ++unsavedAsked();
                b->click();
                return;
            }
        }
    });
    timer->start(20);
}

/// Each test as on a new bench: nothing remembered (the last port, format, reference…), no
/// sound unless a test asks for it, sessions kept in the test's data home, and unsaved work
/// discarded when a test puts it away.
inline void freshSettings()
{
    QSettings s;
    s.clear();
    s.setValue("bench/sound", false);
    unsavedAnswer() = QStringLiteral("discard");
    answerUnsavedQuestions();
}

/// Saves a picture for the README when MAGBENCH_SHOT_DIR says where.
inline void shoot(QWidget& w, const QString& name)
{
    const QString dir = qEnvironmentVariable("MAGBENCH_SHOT_DIR");
    if (dir.isEmpty())
        return;
    QTest::qWait(150); // laid out and drawn as the operator would see it
    w.grab().save(dir + '/' + name);
}

/// A window over its own controller, as the program makes it.
struct Bench
{
    magbench::BenchController controller;
    magbench::MainWindow window{controller};
    explicit Bench(QSize size = {1280, 820})
    {
        window.resize(size);
        window.show();
    }
};

/// The simulated bench collected until every gate passes.
inline void collectToPass(Bench& b)
{
    b.window.startSimulated();
    QTRY_VERIFY_WITH_TIMEOUT(b.controller.stopped(), 90000);
    QVERIFY(b.controller.collection().finished());
}

/// The simulated bench finished on request early: a FAIL (too little coverage).
inline void collectToFail(Bench& b)
{
    b.window.startSimulated();
    QTRY_VERIFY_WITH_TIMEOUT(b.controller.collection().accepted() > 40, 20000);
    QVERIFY(b.window.finishNow());
    QVERIFY(b.controller.stopped());
    QVERIFY(!b.controller.collection().fit()->passed);
}

/// A recording calibrated from the window, and on show.
inline void calibrate(magbench::MainWindow& window, const QString& path)
{
    window.calibrateRecordingFile(path);
    QTRY_VERIFY_WITH_TIMEOUT(!window.recordingJobRunning(), 60000);
    QCOMPARE(window.origin(), magbench::MainWindow::Origin::Recording);
}

} // namespace guitest
