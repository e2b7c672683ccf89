// The window's actions: one each, shared by the action bar and the menus, each enabled only
// where it can act on what is on show (updateActions()); and the Help menu's dialogs.
#include "MainWindow.h"

#include "ConnectionPanel.h"
#include "HelpDialog.h"

#include <QAction>
#include <QMenuBar>
#include <QToolBar>

namespace magbench {

void MainWindow::buildActions()
{
    // One action each, shared by the action bar and the menus: enabled only when it can act
    // on what is on show (updateActions()).
    m_saveAction = new QAction(tr("&Save profile…"), this);
    m_saveAction->setShortcut(QKeySequence::Save);
    connect(m_saveAction, &QAction::triggered, this, &MainWindow::saveProfileAs);
    m_certificateAction = new QAction(tr("&Certificate…"), this);
    m_certificateAction->setShortcut(QKeySequence::Print);
    connect(m_certificateAction, &QAction::triggered, this, &MainWindow::certificateDialog);
    m_exportAction = new QAction(tr("&Export for firmware…"), this);
    m_exportAction->setShortcut(QKeySequence(tr("Ctrl+E")));
    connect(m_exportAction, &QAction::triggered, this, &MainWindow::exportDialog);
    m_writeAction = new QAction(tr("&Write to device…"), this);
    // Not Ctrl+W (or Ctrl+Shift+W): those close windows on every desktop.
    m_writeAction->setShortcut(QKeySequence(tr("Ctrl+U")));
    connect(m_writeAction, &QAction::triggered, this, &MainWindow::writeToDeviceAsked);
    m_finishAction = new QAction(tr("&Finish now"), this);
    m_finishAction->setShortcut(QKeySequence(tr("Ctrl+Return")));
    connect(m_finishAction, &QAction::triggered, this, &MainWindow::finishNow);
    m_restartAction = new QAction(tr("&Restart"), this);
    m_restartAction->setShortcut(QKeySequence(tr("Ctrl+R")));
    connect(m_restartAction, &QAction::triggered, this, &MainWindow::restart);
    m_saveAction->setObjectName("actionSave");
    m_certificateAction->setObjectName("actionCertificate");
    m_writeAction->setObjectName("actionWrite");
    m_finishAction->setObjectName("actionFinish");
    m_restartAction->setObjectName("actionRestart");
    auto* settingsAction = new QAction(tr("&Bench settings…"), this);
    connect(settingsAction, &QAction::triggered, this, &MainWindow::benchSettingsDialog);

    auto* bar = new QToolBar(tr("Actions"));
    bar->setObjectName("actionBar");
    bar->setMovable(false);
    bar->setFloatable(false);
    bar->setContextMenuPolicy(Qt::PreventContextMenu); // it cannot be hidden by mistake
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    for (QAction* a : {m_saveAction, m_certificateAction, m_writeAction})
        bar->addAction(a);
    bar->addSeparator();
    bar->addAction(m_finishAction);
    bar->addAction(m_restartAction);
    auto* spacer = new QWidget;
    spacer->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    bar->addWidget(spacer);
    bar->addAction(settingsAction);
    addToolBar(Qt::TopToolBarArea, bar);
    setContextMenuPolicy(Qt::NoContextMenu);

    auto* file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open profile to verify…"), QKeySequence::Open, this,
                    &MainWindow::openProfileDialog);
    file->addAction(tr("&Calibrate a recording…"), QKeySequence(tr("Ctrl+L")), this,
                    &MainWindow::openRecordingDialog);
    file->addAction(tr("Sessions…"), this, &MainWindow::sessionsDialog)
        ->setObjectName("actionSessions");
    file->addAction(m_saveAction);
    file->addAction(m_exportAction);
    file->addAction(m_certificateAction);
    file->addSeparator();
    file->addAction(settingsAction);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);
    auto* device = menuBar()->addMenu(tr("&Device"));
    // Connect with what the connection panel says; each enabled when it applies (updateLink()).
    m_connectAction = device->addAction(tr("&Connect"), QKeySequence(tr("Ctrl+K")), m_connection,
                                        &ConnectionPanel::connectNow);
    m_connectAction->setObjectName("actionConnect");
    m_connectAction->setToolTip(tr("Open the port chosen in the connection panel (Ctrl+K)."));
    m_disconnectAction = device->addAction(tr("&Disconnect"), QKeySequence(tr("Ctrl+D")),
                                           &m_controller, &BenchController::disconnectDevice);
    m_disconnectAction->setObjectName("actionDisconnect");
    m_disconnectAction->setToolTip(tr("Close the port, or stop waiting for it (Ctrl+D)."));
    m_disconnectAction->setEnabled(false);
    device->addAction(tr("&Simulated magnetometer"), QKeySequence(tr("Ctrl+M")), this,
                      [this] { startSimulated(); });
    device->addSeparator();
    device->addAction(m_finishAction);
    device->addAction(m_writeAction);
    device->addAction(m_restartAction);
    auto* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Quick guide"), QKeySequence::HelpContents, this, &MainWindow::showGuide)
        ->setObjectName("actionGuide");
    help->addAction(tr("&Keyboard shortcuts"), this, [this] {
        auto* dialog = new HelpDialog(this, HelpDialog::Shortcuts);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->open();
    });
    help->addAction(tr("&About MagBench"), this, &MainWindow::showAbout)
        ->setObjectName("actionAbout");
    // The toolbar's buttons say what they do when pointed at.
    m_certificateAction->setToolTip(tr("The calibration certificate of what is on show, as PDF "
                                       "(Ctrl+P)."));
    m_exportAction->setToolTip(tr("Write the calibration for a firmware: MotionCal, ArduPilot, "
                                  "PX4, a C header or JSON (Ctrl+E)."));
    m_restartAction->setToolTip(tr("Start the collection afresh, for another sensor or another "
                                   "try (Ctrl+R)."));
    settingsAction->setToolTip(tr("The bench: reference field, units, gates, history, sound."));
}

void MainWindow::showGuide()
{
    auto* dialog = new HelpDialog(this, HelpDialog::Guide);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

void MainWindow::showAbout()
{
    auto* dialog = new HelpDialog(this, HelpDialog::About);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
}

} // namespace magbench
