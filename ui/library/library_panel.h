#pragma once
// The scenario library: the scenarios saved in the results database, with thumbnails and a
// search box; open, save the current one into it, duplicate, rename, delete (undoable),
// import files and export to files.
#include <QWidget>

#include <memory>

class QHBoxLayout;
class QListWidget;
class QLineEdit;
class QLabel;
class QUndoStack;

namespace seeker {
class Store;
struct Scenario;
}  // namespace seeker

namespace seeker::ui {

class ScenarioDocument;

class LibraryPanel : public QWidget {
    Q_OBJECT
public:
    LibraryPanel(ScenarioDocument* doc, QWidget* parent = nullptr);
    ~LibraryPanel() override;

    // Opens the database (nullptr store: none, with the reason shown).
    bool openDatabase(const QString& path, QString& error);
    Store* store() const { return store_.get(); }

    // The panel's operations, also used by tests (they report failures through error).
    bool saveCurrent(const QString& name, QString& error);
    bool openEntry(qint64 id, QString& error);
    bool duplicateEntry(qint64 id, const QString& name, QString& error);
    bool renameEntry(qint64 id, const QString& name, QString& error);
    bool deleteEntry(qint64 id, QString& error);  // undoable through undoStack()
    int importFiles(const QStringList& paths, QStringList& errors);
    // On a fresh database (no library entry, no run), the shipped scenarios (env*, search*,
    // geo-*) go into the library; returns how many. A database in use is left as it is.
    int addShippedScenariosIfFresh(QStringList& errors);
    // The shipped scenario files, sorted by name.
    static QStringList shippedScenarioFiles();
    bool exportEntry(qint64 id, const QString& path, QString& error);
    QList<qint64> entryIds() const;
    QString entryName(qint64 id) const;
    void setFilter(const QString& text);
    QUndoStack* undoStack() { return undo_; }
    void refresh();

private:
    qint64 currentId() const;
    // Opens an entry from the panel (double-click, Open): first asks about unsaved edits.
    void openAsked(qint64 id);
    // The constructor's parts: the Save / Open / Import buttons and an entry's context menu.
    QHBoxLayout* buildButtons();
    void showEntryMenu(const QPoint& pos);
    void report(bool ok, const QString& err);  // a failed action's reason, in a message box
    static QByteArray thumbnail(const Scenario& s);

    ScenarioDocument* doc_;
    std::unique_ptr<Store> store_;
    QListWidget* list_;
    QLineEdit* search_;
    QLabel* status_;
    QUndoStack* undo_;
};

}  // namespace seeker::ui
