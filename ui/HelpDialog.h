#pragma once

#include <QDialog>
#include <QStringList>

class QLabel;
class QTabWidget;

namespace magbench {

/// The Help menu's window: the quick guide (the four steps of the collection with their
/// pictures), what each quality gate checks and what to do when it fails, the keyboard
/// shortcuts of the window (read from its actions), and About (version and licences).
class HelpDialog : public QDialog
{
    Q_OBJECT

public:
    enum Page { Guide, Gates, Shortcuts, About };

    /// `window`: whose actions' shortcuts are listed.
    explicit HelpDialog(QWidget* window, Page page = Guide, QWidget* parent = nullptr);

    void showPage(Page page);
    Page page() const;

    /// The steps' titles as shown, in order.
    QStringList stepTitles() const { return m_stepTitles; }
    /// The step pictures shown beside them.
    int pictureCount() const;
    /// Every text of the gates page, one label a line.
    QString gatesText() const;
    /// "Ctrl+S  Save profile" lines, one per action with a shortcut.
    QStringList shortcutLines() const { return m_shortcuts; }
    QString aboutText() const;

    /// The actions of `window` that have a shortcut, as "shortcut — what it does" pairs, in the
    /// order the menus hold them; each action once.
    static QList<QPair<QString, QString>> shortcutsOf(const QWidget* window);

private:
    QWidget* guidePage();
    QWidget* gatesPage();
    QWidget* shortcutsPage(const QWidget* window);
    QWidget* aboutPage();

    QTabWidget* m_tabs;
    QStringList m_stepTitles;
    QStringList m_shortcuts;
    QList<QLabel*> m_gateLabels;
    QLabel* m_about = nullptr;
};

} // namespace magbench
