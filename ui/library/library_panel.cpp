#include "library/library_panel.h"

#include <QBuffer>
#include <QDir>
#include <QFileInfo>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include "core/install_paths.h"
#include "editor/map_scene.h"
#include "editor/scenario_document.h"
#include "scenario_io/scenario_io.h"
#include "store/store.h"

namespace seeker::ui {

namespace {
// Putting a deleted entry back: the content is still in the database (scenarios are kept).
class DeleteEntryCommand : public QUndoCommand {
public:
    DeleteEntryCommand(LibraryPanel* panel, Store* store, LibraryEntry entry, std::string content)
        : QUndoCommand("Delete \"" + QString::fromStdString(entry.name) + "\" from the library"),
          panel_(panel),
          store_(store),
          entry_(std::move(entry)),
          content_(std::move(content)) {}
    void redo() override {
        store_->deleteLibraryEntry(entry_.id);
        panel_->refresh();
    }
    void undo() override {
        int64_t id = 0;
        if (store_->saveToLibrary(entry_.name, entry_.hash, content_, entry_.thumbnail, id)) entry_.id = id;
        panel_->refresh();
    }

private:
    LibraryPanel* panel_;
    Store* store_;
    LibraryEntry entry_;
    std::string content_;
};
}  // namespace

LibraryPanel::LibraryPanel(ScenarioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc), undo_(new QUndoStack(this)) {
    auto* v = new QVBoxLayout(this);
    search_ = new QLineEdit;
    search_->setPlaceholderText("Search by name");
    search_->setClearButtonEnabled(true);
    v->addWidget(search_);
    list_ = new QListWidget;
    list_->setViewMode(QListView::IconMode);
    list_->setIconSize(QSize(96, 96));
    list_->setResizeMode(QListView::Adjust);
    list_->setMovement(QListView::Static);
    list_->setContextMenuPolicy(Qt::CustomContextMenu);
    v->addWidget(list_, 1);
    v->addLayout(buildButtons());
    status_ = new QLabel;
    status_->setWordWrap(true);
    v->addWidget(status_);
    connect(search_, &QLineEdit::textChanged, this, &LibraryPanel::setFilter);
    connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* it) { openAsked(it->data(Qt::UserRole).toLongLong()); });
    connect(list_, &QListWidget::customContextMenuRequested, this, &LibraryPanel::showEntryMenu);
}

void LibraryPanel::openAsked(qint64 id) {
    if (!doc_->mayReplace()) return;  // unsaved edits kept, as the user chose
    QString err;
    report(openEntry(id, err), err);
}

void LibraryPanel::report(bool ok, const QString& err) {
    if (!ok && !err.isEmpty()) QMessageBox::warning(this, "Scenario library", err);
}

QHBoxLayout* LibraryPanel::buildButtons() {
    auto* buttons = new QHBoxLayout;
    auto button = [&](const QString& text, const QString& tip, auto fn) {
        auto* b = new QToolButton;
        b->setText(text);
        b->setToolTip(tip);
        connect(b, &QToolButton::clicked, this, fn);
        buttons->addWidget(b);
    };
    button("Save", "Save the open scenario into the library", [this] {
        bool ok = false;
        const QString name =
            QInputDialog::getText(this, "Save into library", "Name:", QLineEdit::Normal, QString::fromStdString(doc_->scenario().name), &ok);
        QString err;
        if (ok) report(saveCurrent(name, err), err);
    });
    button("Open", "Open the selected scenario", [this] {
        if (currentId() > 0) openAsked(currentId());
    });
    button("Import", "Import scenario files", [this] {
        const QStringList files = QFileDialog::getOpenFileNames(this, "Import scenarios", {}, "Seeker scenarios (*.json);;All files (*)");
        QStringList errors;
        const int n = importFiles(files, errors);
        if (!errors.isEmpty())
            QMessageBox::warning(this, "Import", QString("Imported %1, refused %2:\n\n%3").arg(n).arg(errors.size()).arg(errors.join("\n")));
    });
    buttons->addStretch(1);
    return buttons;
}

void LibraryPanel::showEntryMenu(const QPoint& pos) {
    const qint64 id = currentId();
    if (id <= 0) return;
    QMenu m;
    m.addAction("Open", [=] { openAsked(id); });
    m.addAction("Duplicate", [=] {
        QString err;
        report(duplicateEntry(id, entryName(id) + " copy", err), err);
    });
    m.addAction("Rename...", [=] {
        bool ok = false;
        const QString name = QInputDialog::getText(this, "Rename", "Name:", QLineEdit::Normal, entryName(id), &ok);
        QString err;
        if (ok) report(renameEntry(id, name, err), err);
    });
    m.addAction("Export...", [=] {
        const QString path = QFileDialog::getSaveFileName(this, "Export scenario", entryName(id) + ".json", "Seeker scenarios (*.json)");
        QString err;
        if (!path.isEmpty()) report(exportEntry(id, path, err), err);
    });
    m.addSeparator();
    m.addAction("Delete", [=] {
        if (QMessageBox::question(this, "Delete", "Delete \"" + entryName(id) + "\" from the library? (Edit > Undo brings it back)") ==
            QMessageBox::Yes) {
            QString err;
            report(deleteEntry(id, err), err);
        }
    });
    m.exec(list_->viewport()->mapToGlobal(pos));
}

LibraryPanel::~LibraryPanel() = default;

bool LibraryPanel::openDatabase(const QString& path, QString& error) {
    Status err;
    auto s = Store::open(path.toStdString(), Store::Mode::ReadWrite, err);
    if (!s) {
        error = QString::fromStdString(err.error);
        status_->setText("No library: " + error);
        return false;
    }
    store_ = std::move(s);
    status_->setToolTip(QString::fromStdString(store_->path()));
    refresh();
    return true;
}

QByteArray LibraryPanel::thumbnail(const Scenario& s) {
    ScenarioDocument doc;
    doc.reset(s, {});
    MapScene scene(&doc);
    scene.setShowFieldOfObservation(false);
    scene.setSnap(false);
    QImage img(96, 96, QImage::Format_ARGB32);
    img.fill(Qt::white);
    QPainter p(&img);
    p.setRenderHint(QPainter::Antialiasing);
    // Flip y so the picture is as the map shows it.
    p.translate(0, 96);
    p.scale(1, -1);
    scene.render(&p, QRectF(0, 0, 96, 96), QRectF(0, 0, s.world.width, s.world.height));
    p.end();
    QByteArray png;
    QBuffer buf(&png);
    buf.open(QIODevice::WriteOnly);
    img.save(&buf, "PNG");
    return png;
}

void LibraryPanel::refresh() {
    list_->clear();
    if (!store_) return;
    for (const auto& e : store_->library(search_->text().toStdString())) {
        QPixmap pix;
        pix.loadFromData(reinterpret_cast<const uchar*>(e.thumbnail.data()), uint(e.thumbnail.size()), "PNG");
        auto* it = new QListWidgetItem(QIcon(pix), QString::fromStdString(e.name));
        it->setData(Qt::UserRole, qint64(e.id));
        it->setToolTip(QString::fromStdString(e.name + "\nsaved " + e.modifiedAt));
        list_->addItem(it);
    }
    status_->setText(list_->count() == 1 ? QString("1 scenario") : QString("%1 scenarios").arg(list_->count()));
}

void LibraryPanel::setFilter(const QString& text) {
    if (search_->text() != text) search_->setText(text);
    refresh();
}

qint64 LibraryPanel::currentId() const {
    auto* it = list_->currentItem();
    return it ? it->data(Qt::UserRole).toLongLong() : 0;
}

QList<qint64> LibraryPanel::entryIds() const {
    QList<qint64> ids;
    for (int i = 0; i < list_->count(); ++i) ids << list_->item(i)->data(Qt::UserRole).toLongLong();
    return ids;
}

QString LibraryPanel::entryName(qint64 id) const {
    for (int i = 0; i < list_->count(); ++i)
        if (list_->item(i)->data(Qt::UserRole).toLongLong() == id) return list_->item(i)->text();
    return {};
}

bool LibraryPanel::saveCurrent(const QString& name, QString& error) {
    if (!store_) return error = "no library database is open", false;
    if (name.trimmed().isEmpty()) return error = "give the scenario a name", false;
    Scenario s = doc_->scenario();
    s.name = name.trimmed().toStdString();
    int64_t id = 0;
    Status st = store_->saveToLibrary(s.name, scenarioHash(s), scenarioToText(s), thumbnail(s).toStdString(), id);
    if (!st) return error = QString::fromStdString(st.error), false;
    refresh();
    // Said, and an untitled map saved under that name is no longer unsaved work.
    status_->setText("Saved \u201c" + name.trimmed() + "\u201d into the library.");
    if (doc_->filePath().isEmpty()) doc_->markSavedAs(s);
    return true;
}

bool LibraryPanel::openEntry(qint64 id, QString& error) {
    if (!store_) return error = "no library database is open", false;
    auto content = store_->libraryContent(id);
    if (!content) return error = "that entry is no longer in the library", false;
    auto r = parseScenario(*content, entryName(id).toStdString() + " (library)");
    if (!r.ok()) return error = QString::fromStdString(r.errors.front().str()), false;
    doc_->reset(*r.value, {});
    return true;
}

bool LibraryPanel::duplicateEntry(qint64 id, const QString& name, QString& error) {
    if (!store_) return error = "no library database is open", false;
    int64_t nid = 0;
    Status st = store_->duplicateLibraryEntry(id, name.toStdString(), nid);
    if (!st) return error = QString::fromStdString(st.error), false;
    refresh();
    return true;
}

bool LibraryPanel::renameEntry(qint64 id, const QString& name, QString& error) {
    if (!store_) return error = "no library database is open", false;
    Status st = store_->renameLibraryEntry(id, name.trimmed().toStdString());
    if (!st) return error = QString::fromStdString(st.error), false;
    refresh();
    return true;
}

bool LibraryPanel::deleteEntry(qint64 id, QString& error) {
    if (!store_) return error = "no library database is open", false;
    for (const auto& e : store_->library())
        if (e.id == id) {
            auto content = store_->libraryContent(id);
            undo_->push(new DeleteEntryCommand(this, store_.get(), e, content.value_or("")));
            return true;
        }
    error = "that entry is no longer in the library";
    return false;
}

QStringList LibraryPanel::shippedScenarioFiles() {
    const QDir dir(QString::fromStdString(shippedDirectory(ShippedData::Scenarios)));
    QStringList out;
    for (const QString& f : dir.entryList({"env*.json", "search*.json", "geo-*.json"}, QDir::Files, QDir::Name)) out << dir.filePath(f);
    return out;
}

int LibraryPanel::addShippedScenariosIfFresh(QStringList& errors) {
    // Once per database: an operator who deletes the examples does not get them back.
    if (!store_ || store_->meta("examples_added") || !store_->library().empty() || !store_->runs().empty()) return 0;
    const int n = importFiles(shippedScenarioFiles(), errors);
    if (Status st = store_->setMeta("examples_added", std::to_string(n)); !st) errors << QString::fromStdString(st.error);
    refresh();
    return n;
}

int LibraryPanel::importFiles(const QStringList& paths, QStringList& errors) {
    if (!store_) {
        errors << "no library database is open";
        return 0;
    }
    int n = 0;
    for (const QString& p : paths) {
        auto r = loadScenarioFile(p.toStdString());
        if (!r.ok()) {
            errors << QString::fromStdString(r.errors.front().str());
            continue;
        }
        Scenario s = *r.value;
        if (s.name.empty()) s.name = QFileInfo(p).completeBaseName().toStdString();
        int64_t id = 0;
        Status st = store_->saveToLibrary(s.name, scenarioHash(s), scenarioToText(s), thumbnail(s).toStdString(), id);
        if (!st)
            errors << QString::fromStdString(st.error);
        else
            ++n;
    }
    refresh();
    return n;
}

bool LibraryPanel::exportEntry(qint64 id, const QString& path, QString& error) {
    if (!store_) return error = "no library database is open", false;
    auto content = store_->libraryContent(id);
    if (!content) return error = "that entry is no longer in the library", false;
    auto r = parseScenario(*content, "library");
    if (!r.ok()) return error = QString::fromStdString(r.errors.front().str()), false;
    if (Status st = saveScenarioFile(path.toStdString(), *r.value); !st) return error = QString::fromStdString(st.error), false;
    return true;
}

}  // namespace seeker::ui
