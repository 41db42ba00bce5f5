#include "store/store.h"

#include "core/file_io.h"
#include "core/format.h"
#include "core/install_paths.h"

#include <algorithm>
#include <cctype>

#include <sqlite3.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include "seeker_version.h"

namespace seeker {

namespace {

const char* kSchemaV1 = R"SQL(
CREATE TABLE scenarios (
  id INTEGER PRIMARY KEY,
  hash TEXT NOT NULL UNIQUE,
  name TEXT NOT NULL,
  content TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
CREATE TABLE runs (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ('train', 'eval', 'compare')),
  status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'failed', 'cancelled', 'interrupted')),
  scenario_id INTEGER REFERENCES scenarios(id),
  seed INTEGER,
  started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  finished_at TEXT,
  program_version TEXT NOT NULL,
  config TEXT NOT NULL DEFAULT '{}',
  message TEXT,
  pid INTEGER,
  host TEXT
);
CREATE TABLE params (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  key TEXT NOT NULL,
  value TEXT NOT NULL,
  PRIMARY KEY (run_id, key)
);
CREATE TABLE metric_series (
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  key TEXT NOT NULL,
  step INTEGER NOT NULL,
  value REAL,
  special TEXT CHECK (special IN ('nan', 'inf', '-inf')),
  PRIMARY KEY (run_id, key, step)
) WITHOUT ROWID;
CREATE TABLE episodes (
  id INTEGER PRIMARY KEY,
  run_id INTEGER NOT NULL REFERENCES runs(id) ON DELETE CASCADE,
  planner TEXT NOT NULL,
  episode_index INTEGER NOT NULL,
  seed INTEGER NOT NULL,
  metrics TEXT NOT NULL,
  UNIQUE (run_id, planner, episode_index)
);
CREATE TABLE trajectories (
  episode_id INTEGER PRIMARY KEY REFERENCES episodes(id) ON DELETE CASCADE,
  data TEXT NOT NULL
);
CREATE TABLE artifacts (
  id INTEGER PRIMARY KEY,
  run_id INTEGER REFERENCES runs(id) ON DELETE CASCADE,
  kind TEXT NOT NULL,
  path TEXT NOT NULL,
  sha256 TEXT NOT NULL,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
)SQL";

// Version 2: runs get a user label; episodes are found by run quickly.
const char* kSchemaV2 = R"SQL(
ALTER TABLE runs ADD COLUMN label TEXT;
CREATE INDEX episodes_by_run ON episodes(run_id);
)SQL";

// Version 3: the scenario library, named entries over content-addressed scenarios.
const char* kSchemaV3 = R"SQL(
CREATE TABLE library (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE,
  scenario_id INTEGER NOT NULL REFERENCES scenarios(id),
  thumbnail BLOB,
  created_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  modified_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);
)SQL";

// Version 4: benchmark runs. SQLite cannot change a CHECK constraint in place, so the runs
// table is rebuilt (its documented procedure: foreign keys off around it, the new table filled,
// the old dropped, the new renamed; the children keep referring to "runs").
// The runs table rebuilt with the run kinds given (SQLite cannot change a CHECK constraint in
// place): versions 4 and 6.
std::string rebuildRuns(const std::string& kinds) {
    return R"SQL(
CREATE TABLE runs_new (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL CHECK (kind IN ()SQL" +
           kinds + R"SQL()),
  status TEXT NOT NULL CHECK (status IN ('running', 'completed', 'failed', 'cancelled', 'interrupted')),
  scenario_id INTEGER REFERENCES scenarios(id),
  seed INTEGER,
  started_at TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now')),
  finished_at TEXT,
  program_version TEXT NOT NULL,
  config TEXT NOT NULL DEFAULT '{}',
  message TEXT,
  pid INTEGER,
  host TEXT,
  label TEXT
);
INSERT INTO runs_new (id, kind, status, scenario_id, seed, started_at, finished_at, program_version, config, message, pid, host, label)
  SELECT id, kind, status, scenario_id, seed, started_at, finished_at, program_version, config, message, pid, host, label FROM runs;
DROP TABLE runs;
ALTER TABLE runs_new RENAME TO runs;
)SQL";
}
const std::string kSchemaV4 = rebuildRuns("'train', 'eval', 'compare', 'benchmark'");

// Version 5: facts about the database itself (e.g. that the shipped examples were added once).
const char* kSchemaV5 = R"SQL(
CREATE TABLE meta (
  key TEXT PRIMARY KEY,
  value TEXT NOT NULL
);
)SQL";

// Version 6: the generalist's training runs (kind train-generalist), the runs table rebuilt
// as in version 4.
const std::string kSchemaV6 = rebuildRuns("'train', 'eval', 'compare', 'benchmark', 'train-generalist'");

class Stmt {
public:
    Stmt(sqlite3* db, const char* sql) { rc_ = sqlite3_prepare_v2(db, sql, -1, &s_, nullptr); }
    ~Stmt() { sqlite3_finalize(s_); }
    bool ok() const { return rc_ == SQLITE_OK; }
    Stmt& bind(int i, int64_t v) {
        sqlite3_bind_int64(s_, i, v);
        return *this;
    }
    Stmt& bind(int i, double v) {
        sqlite3_bind_double(s_, i, v);
        return *this;
    }
    Stmt& bind(int i, const std::string& v) {
        sqlite3_bind_text(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    Stmt& bindNull(int i) {
        sqlite3_bind_null(s_, i);
        return *this;
    }
    Stmt& bindBlob(int i, const std::string& v) {
        sqlite3_bind_blob(s_, i, v.data(), int(v.size()), SQLITE_TRANSIENT);
        return *this;
    }
    std::string blob(int c) const {
        const void* b = sqlite3_column_blob(s_, c);
        return b ? std::string(static_cast<const char*>(b), size_t(sqlite3_column_bytes(s_, c))) : std::string();
    }
    int step() { return rc_ = sqlite3_step(s_); }
    void reset() {
        sqlite3_reset(s_);
        sqlite3_clear_bindings(s_);
    }
    int rc() const { return rc_; }
    int64_t i64(int c) const { return sqlite3_column_int64(s_, c); }
    double f64(int c) const { return sqlite3_column_double(s_, c); }
    bool isNull(int c) const { return sqlite3_column_type(s_, c) == SQLITE_NULL; }
    std::string text(int c) const {
        const unsigned char* t = sqlite3_column_text(s_, c);
        return t ? std::string(reinterpret_cast<const char*>(t), size_t(sqlite3_column_bytes(s_, c))) : std::string();
    }

private:
    sqlite3_stmt* s_ = nullptr;
    int rc_;
};

std::string explain(sqlite3* db, int rc) {
    const int primary = rc & 0xff;
    const std::string detail = db ? sqlite3_errmsg(db) : sqlite3_errstr(rc);
    switch (primary) {
        case SQLITE_FULL: return "the disk is full (" + detail + ")";
        case SQLITE_READONLY: return "the database is read-only (" + detail + ")";
        case SQLITE_BUSY:
        case SQLITE_LOCKED: return "the database is locked by another program (waited 5 s)";
        case SQLITE_NOTADB: return "not a SQLite database";
        case SQLITE_CORRUPT: return "the database is damaged (" + detail + ")";
        case SQLITE_CANTOPEN: return "cannot open the file (" + detail + ")";
        case SQLITE_IOERR: return "input/output error (" + detail + ")";
        default: return detail;
    }
}

// What kind of failure a SQLite result code is.
ErrorKind errorKindOf(int rc) {
    switch (rc & 0xff) {
        case SQLITE_FULL: return ErrorKind::NoSpace;
        case SQLITE_READONLY: return ErrorKind::ReadOnly;
        case SQLITE_BUSY:
        case SQLITE_LOCKED: return ErrorKind::Busy;
        case SQLITE_NOTADB:
        case SQLITE_CORRUPT: return ErrorKind::Damaged;
        case SQLITE_CANTOPEN:
        case SQLITE_IOERR: return ErrorKind::Io;
        case SQLITE_CONSTRAINT:
        case SQLITE_MISMATCH:
        case SQLITE_TOOBIG: return ErrorKind::BadInput;
        case SQLITE_INTERRUPT: return ErrorKind::Cancelled;
        default: return ErrorKind::Internal;
    }
}

std::string hostName() {
    char buf[256] = {};
    if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
    return buf;
}

bool processAlive(int64_t pid) {
    if (pid <= 0) return false;
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

bool makeParentDirs(const std::string& path) {
    const auto slash = path.rfind('/');
    if (slash == std::string::npos || slash == 0) return true;
    const std::string dir = path.substr(0, slash);
    for (size_t i = 1; i <= dir.size(); ++i)
        if (i == dir.size() || dir[i] == '/') {
            const std::string part = dir.substr(0, i);
            if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
        }
    return true;
}

bool folderWritable(const std::string& path) {
    const size_t slash = path.rfind('/');
    const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
    return ::faccessat(AT_FDCWD, dir.c_str(), W_OK | X_OK, AT_EACCESS) == 0;  // as this process acts, not as it started
}

// A file name as the path of a file: URI (RFC 3986), made absolute.
std::string uriPath(const std::string& path) {
    std::string abs = path;
    if (path.empty() || path[0] != '/') {
        char* cwd = ::getcwd(nullptr, 0);
        abs = std::string(cwd ? cwd : ".") + "/" + path;
        std::free(cwd);
    }
    std::string out;
    for (unsigned char c : abs) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~')
            out += char(c);
        else {
            char buf[4];
            std::snprintf(buf, sizeof buf, "%%%02X", c);
            out += buf;
        }
    }
    return out;
}

// Why a database is not Seeker's (empty when it is, or when it is empty): tables but no Seeker
// schema version, or a schema version without Seeker's tables.
std::string foreignDatabase(sqlite3* db) {
    std::vector<std::string> tables;
    {
        Stmt q(db, "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name");
        while (q.step() == SQLITE_ROW) tables.push_back(q.text(0));
    }
    int version = 0;
    {
        Stmt q(db, "PRAGMA user_version");
        if (q.step() == SQLITE_ROW) version = int(q.i64(0));
    }
    const bool hasRuns = std::find(tables.begin(), tables.end(), "runs") != tables.end();
    const bool hasScenarios = std::find(tables.begin(), tables.end(), "scenarios") != tables.end();
    if (tables.empty() && version == 0) return "";
    if (version > 0 && hasRuns && hasScenarios) return "";
    std::string list;
    for (size_t i = 0; i < tables.size() && i < 5; ++i) list += (i ? ", " : "") + tables[i];
    if (tables.size() > 5) list += ", ...";
    return "not a Seeker database (" + (tables.empty() ? std::string("no tables") : "tables " + list) +
           (version > 0 ? ", schema version " + std::to_string(version) : std::string(", no Seeker schema")) + ")";
}

}  // namespace

std::string encodeNumberJson(double v) {
    if (!std::isfinite(v)) return std::string("\"") + nonFiniteWord(v) + "\"";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

const std::vector<const char*>& Store::migrations() {
    static const std::vector<const char*> m = {kSchemaV1, kSchemaV2, kSchemaV3, kSchemaV4.c_str(), kSchemaV5, kSchemaV6.c_str()};
    return m;
}

std::string Store::sqliteVersion() { return sqlite3_libversion(); }

std::string Store::defaultPath() { return userFolder(UserFolder::Data) + "/seeker.db"; }

namespace {

// What the path is, before SQLite opens it: a FIFO, device or socket is refused (opening a FIFO
// waits for a writer), and recording needs its folder (the journal lives beside the file).
Status checkDatabasePath(const std::string& path, Store::Mode mode) {
    struct stat st {};
    const bool exists = ::stat(path.c_str(), &st) == 0;
    if (mode == Store::Mode::ReadOnly && !exists) return Status::failure("no database here", ErrorKind::NotFound);
    if (exists && S_ISDIR(st.st_mode)) return Status::failure("is a directory, not a database file", ErrorKind::BadInput);
    if (Status why = exists && !S_ISREG(st.st_mode) ? checkRegularFile(path, size_t(-1)) : Status{}; !why) return why;
    if (mode == Store::Mode::ReadWrite && !makeParentDirs(path)) return Status::failure("cannot create its directory", ErrorKind::Denied);
    // A read-only folder is refused, root included.
    if (Status why = mode == Store::Mode::ReadWrite ? checkOutputFolder(path) : Status{}; !why)
        return Status::failure("the database is read-only here: " + why.error + "; cannot record runs", ErrorKind::ReadOnly);
    return {};
}

// The connection, checked sound (quick_check) and Seeker's; db is set (to close) even on a failure.
Status openConnection(const std::string& path, Store::Mode mode, sqlite3*& db) {
    int flags = (mode == Store::Mode::ReadOnly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE) | SQLITE_OPEN_NOMUTEX;
    // Reading in a folder this user may not write: SQLite could not create the journal's shared
    // memory beside the file, so the file is opened as immutable (what the last writer
    // checkpointed is read; nothing is locked or written).
    std::string name = path;
    if (mode == Store::Mode::ReadOnly && !folderWritable(path)) {
        name = "file:" + uriPath(path) + "?immutable=1";
        flags |= SQLITE_OPEN_URI;
    }
    int rc = sqlite3_open_v2(name.c_str(), &db, flags, nullptr);
    if (rc != SQLITE_OK) return Status::failure(explain(db, rc), errorKindOf(rc));
    sqlite3_extended_result_codes(db, 1);
    sqlite3_busy_timeout(db, 5000);
    if (mode == Store::Mode::ReadWrite && sqlite3_db_readonly(db, "main") == 1)
        return Status::failure("the database is read-only (no permission to write it or its folder): cannot record runs", ErrorKind::ReadOnly);
    {
        Stmt q(db, "PRAGMA quick_check");
        if (!q.ok()) return Status::failure(explain(db, sqlite3_errcode(db)), errorKindOf(sqlite3_errcode(db)));
        rc = q.step();
        if (rc != SQLITE_ROW) return Status::failure(explain(db, rc), errorKindOf(rc));
        const std::string verdict = q.text(0);
        if (verdict != "ok") return Status::failure("the database is damaged (quick_check: " + verdict + ")", ErrorKind::Damaged);
    }
    // Another program's database is refused before anything in it changes.
    if (std::string why = foreignDatabase(db); !why.empty()) return Status::failure(why + ": not opened, not changed", ErrorKind::BadInput);
    return {};
}

}  // namespace

std::unique_ptr<Store> Store::open(const std::string& path, Mode mode, Status& error) {
    sqlite3* db = nullptr;
    Status opened = checkDatabasePath(path, mode);
    if (opened) opened = openConnection(path, mode, db);
    if (!opened) {
        error = Status::failure(path + ": " + opened.error, opened.kind);
        if (db) sqlite3_close_v2(db);  // _v2: a statement still open in this scope is finalised after
        return nullptr;
    }
    std::unique_ptr<Store> s(new Store(db, path, mode));
    if (Status fk = s->exec("PRAGMA foreign_keys = ON"); !fk) return error = fk, nullptr;
    const int version = s->schemaVersion();
    if (version > kSchemaVersion)
        return error = Status::failure(path + ": made by a newer Seeker (schema version " + std::to_string(version) + "; this Seeker knows up to " +
                                           std::to_string(kSchemaVersion) + "): not opened, not changed",
                                       ErrorKind::Unsupported),
               nullptr;
    if (mode == Mode::ReadOnly) {
        if (version < kSchemaVersion)
            return error = Status::failure(path + ": schema version " + std::to_string(version) + " is older than this Seeker's (" +
                                               std::to_string(kSchemaVersion) + "); open it once for writing to upgrade it",
                                           ErrorKind::Unsupported),
                   nullptr;
        return s;
    }
    {
        Stmt wal(db, "PRAGMA journal_mode = WAL");
        if (wal.step() != SQLITE_ROW)
            return error = Status::failure(path + ": cannot switch to WAL journaling: " + explain(db, wal.rc()), errorKindOf(wal.rc())), nullptr;
    }
    if (Status up = s->upgradeFrom(version); !up) return error = Status::failure(path + ": " + up.error, up.kind), nullptr;
    if (Status fk = s->exec("PRAGMA foreign_keys = ON"); !fk) return error = fk.at(path), nullptr;
    s->interruptDeadRuns();
    return s;
}

// Foreign keys are off while the schema changes (a rebuilt table must not cascade), checked
// inside each migration's transaction; the caller turns them on again.
Status Store::upgradeFrom(int version) {
    if (version < kSchemaVersion) exec("PRAGMA foreign_keys = OFF");
    for (int v = version; v < kSchemaVersion; ++v) {
        Status m = inTransaction([&]() -> Status {
            if (schemaVersion() != v) return {};  // another process migrated meanwhile
            if (Status e = exec(migrations()[size_t(v)]); !e) return e;
            {
                Stmt fk(db_, "PRAGMA foreign_key_check");
                if (fk.step() == SQLITE_ROW) return Status::failure("the upgrade would break a reference between tables", ErrorKind::Damaged);
            }
            return exec(("PRAGMA user_version = " + std::to_string(v + 1)).c_str());
        });
        if (!m) return Status::failure("cannot upgrade the schema to version " + std::to_string(v + 1) + ": " + m.error, m.kind);
    }
    return {};
}

// Runs left "running" by a process on this machine that no longer exists were interrupted.
void Store::interruptDeadRuns() {
    std::vector<int64_t> dead;
    {
        Stmt q(db_, "SELECT id, pid FROM runs WHERE status = 'running' AND host = ?1");
        q.bind(1, hostName());
        while (q.step() == SQLITE_ROW)
            if (!processAlive(q.i64(1))) dead.push_back(q.i64(0));
    }
    for (int64_t id : dead) finishRun(id, RunStatus::Interrupted, "the process recording this run ended before it finished");
}

Store::~Store() {
    if (db_) sqlite3_close_v2(db_);
}

int Store::schemaVersion() const {
    Stmt q(db_, "PRAGMA user_version");
    return q.step() == SQLITE_ROW ? int(q.i64(0)) : -1;
}

Status Store::fail(const char* what) const {
    const int rc = sqlite3_extended_errcode(db_);
    return Status::failure(path_ + ": " + what + ": " + explain(db_, rc), errorKindOf(rc));
}

Status Store::exec(const char* sql) {
    char* msg = nullptr;
    const int rc = sqlite3_exec(db_, sql, nullptr, nullptr, &msg);
    sqlite3_free(msg);
    if (rc != SQLITE_OK) return Status::failure(path_ + ": " + explain(db_, rc), errorKindOf(rc));
    return {};
}

Status Store::inTransaction(const std::function<Status()>& body) {
    if (Status b = exec("BEGIN IMMEDIATE"); !b) return b;
    Status r = body();
    if (r) r = exec("COMMIT");
    if (!r) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    return r;
}

Status Store::upsertScenario(const std::string& name, const std::string& hash, const std::string& content, int64_t& id) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT INTO scenarios (hash, name, content) VALUES (?1, ?2, ?3) ON CONFLICT (hash) DO NOTHING");
        ins.bind(1, hash).bind(2, name).bind(3, content);
        if (ins.step() != SQLITE_DONE) return fail("saving the scenario");
        Stmt q(db_, "SELECT id FROM scenarios WHERE hash = ?1");
        q.bind(1, hash);
        if (q.step() != SQLITE_ROW) return fail("finding the scenario");
        id = q.i64(0);
        return {};
    });
}

Status Store::beginRun(RunKind kind, int64_t scenarioId, int64_t seed, const std::string& configJson, int64_t& runId) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_,
                 "INSERT INTO runs (kind, status, scenario_id, seed, program_version, config, pid, host) "
                 "VALUES (?1, 'running', ?2, ?3, ?4, ?5, ?6, ?7)");
        ins.bind(1, std::string(runKindName(kind)));
        if (scenarioId > 0)
            ins.bind(2, scenarioId);
        else
            ins.bindNull(2);
        ins.bind(3, seed).bind(4, std::string(SEEKER_VERSION)).bind(5, configJson).bind(6, int64_t(::getpid())).bind(7, hostName());
        if (ins.step() != SQLITE_DONE) return fail("recording the run");
        runId = sqlite3_last_insert_rowid(db_);
        return {};
    });
}

Status Store::finishRun(int64_t runId, RunStatus status, const std::string& message) {
    return inTransaction([&]() -> Status {
        Stmt up(db_, "UPDATE runs SET status = ?1, message = ?2, finished_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?3");
        up.bind(1, std::string(runStatusName(status)));
        if (message.empty())
            up.bindNull(2);
        else
            up.bind(2, message);
        up.bind(3, runId);
        if (up.step() != SQLITE_DONE) return fail("finishing the run");
        return {};
    });
}

Status Store::setParams(int64_t runId, const std::map<std::string, std::string>& params) {
    return inTransaction([&]() -> Status {
        Stmt one(db_, "INSERT OR REPLACE INTO params (run_id, key, value) VALUES (?1, ?2, ?3)");
        for (const auto& [k, v] : params) {
            one.reset();
            one.bind(1, runId).bind(2, k).bind(3, v);
            if (one.step() != SQLITE_DONE) return fail("saving parameters");
        }
        return {};
    });
}

Status Store::appendMetrics(int64_t runId, const std::string& key, const std::vector<MetricPoint>& points) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT OR REPLACE INTO metric_series (run_id, key, step, value, special) VALUES (?1, ?2, ?3, ?4, ?5)");
        for (const auto& p : points) {
            ins.reset();
            ins.bind(1, runId).bind(2, key).bind(3, p.step);
            if (std::isfinite(p.value)) {
                ins.bind(4, p.value).bindNull(5);
            } else {
                ins.bindNull(4).bind(5, std::string(nonFiniteWord(p.value)));
            }
            if (ins.step() != SQLITE_DONE) return fail("saving metrics");
        }
        return {};
    });
}

Status Store::addEpisode(int64_t runId, const std::string& planner, int index, int64_t seed, const std::string& metricsJson,
                         const std::string& trajectoryJson, int64_t& episodeId) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT INTO episodes (run_id, planner, episode_index, seed, metrics) VALUES (?1, ?2, ?3, ?4, ?5)");
        ins.bind(1, runId).bind(2, planner).bind(3, int64_t(index)).bind(4, seed).bind(5, metricsJson);
        if (ins.step() != SQLITE_DONE) return fail("saving an episode");
        episodeId = sqlite3_last_insert_rowid(db_);
        if (!trajectoryJson.empty()) {
            Stmt tr(db_, "INSERT INTO trajectories (episode_id, data) VALUES (?1, ?2)");
            tr.bind(1, episodeId).bind(2, trajectoryJson);
            if (tr.step() != SQLITE_DONE) return fail("saving a trajectory");
        }
        return {};
    });
}

Status Store::addArtifact(int64_t runId, const std::string& kind, const std::string& path, const std::string& sha256) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT INTO artifacts (run_id, kind, path, sha256) VALUES (?1, ?2, ?3, ?4)");
        ins.bind(1, runId).bind(2, kind).bind(3, path).bind(4, sha256);
        if (ins.step() != SQLITE_DONE) return fail("saving an artifact");
        return {};
    });
}

namespace {
const char* kRunColumns =
    "SELECT r.id, r.kind, r.status, IFNULL(r.scenario_id, 0), IFNULL(s.name, ''), IFNULL(r.seed, 0), r.started_at, "
    "IFNULL(r.finished_at, ''), r.program_version, r.config, IFNULL(r.message, ''), IFNULL(r.label, ''), "
    "IFNULL(r.pid, 0), IFNULL(r.host, '') "
    "FROM runs r LEFT JOIN scenarios s ON s.id = r.scenario_id ";

RunRecord readRun(const Stmt& q) {
    RunRecord r;
    r.id = q.i64(0);
    r.kind = q.text(1);
    r.status = q.text(2);
    r.scenarioId = q.i64(3);
    r.scenarioName = q.text(4);
    r.seed = q.i64(5);
    r.startedAt = q.text(6);
    r.finishedAt = q.text(7);
    r.programVersion = q.text(8);
    r.config = q.text(9);
    r.message = q.text(10);
    r.label = q.text(11);
    // A run still marked running whose process on this machine is gone was interrupted, even
    // where this connection may not write that down (a read-only open).
    if (r.is(RunStatus::Running) && q.text(13) == hostName() && !processAlive(q.i64(12))) {
        r.status = runStatusName(RunStatus::Interrupted);
        r.message = "the process recording this run ended before it finished";
    }
    return r;
}
}  // namespace

namespace {

// One run of the attached database "other" copied into main, with its children; newId set.
Status copyRun(sqlite3* db, int64_t oldId, const std::string& tag, int64_t& newId) {
    auto failed = [&](const char* what) {
        return Status::failure(std::string("merging ") + what + ": " + sqlite3_errmsg(db), errorKindOf(sqlite3_extended_errcode(db)));
    };
    Stmt run(db,
             "INSERT INTO main.runs (kind, status, scenario_id, seed, started_at, finished_at, program_version, config, message, pid, host, label) "
             "SELECT r.kind, r.status, (SELECT m.id FROM main.scenarios m JOIN other.scenarios o ON o.hash = m.hash WHERE o.id = r.scenario_id), "
             "r.seed, r.started_at, r.finished_at, r.program_version, r.config, r.message, NULL, r.host, r.label FROM other.runs r WHERE r.id = ?1");
    run.bind(1, oldId);
    if (run.step() != SQLITE_DONE) return failed("a run");
    newId = sqlite3_last_insert_rowid(db);
    const char* children[] = {
        "INSERT INTO main.params (run_id, key, value) SELECT ?2, key, value FROM other.params WHERE run_id = ?1",
        "INSERT INTO main.metric_series (run_id, key, step, value, special) SELECT ?2, key, step, value, special FROM other.metric_series WHERE "
        "run_id = ?1",
        "INSERT INTO main.episodes (run_id, planner, episode_index, seed, metrics) SELECT ?2, planner, episode_index, seed, metrics "
        "FROM other.episodes WHERE run_id = ?1 ORDER BY id",
        "INSERT INTO main.trajectories (episode_id, data) SELECT n.id, t.data FROM other.trajectories t JOIN other.episodes o ON o.id = t.episode_id "
        "JOIN main.episodes n ON n.run_id = ?2 AND n.planner = o.planner AND n.episode_index = o.episode_index WHERE o.run_id = ?1",
        "INSERT INTO main.artifacts (run_id, kind, path, sha256, created_at) SELECT ?2, kind, path, sha256, created_at FROM other.artifacts WHERE "
        "run_id = ?1"};
    for (const char* sql : children) {
        Stmt c(db, sql);
        c.bind(1, oldId).bind(2, newId);
        if (c.step() != SQLITE_DONE) return failed("a run's records");
    }
    Stmt origin(db, "INSERT OR REPLACE INTO main.params (run_id, key, value) VALUES (?1, 'origin', ?2)");
    origin.bind(1, newId).bind(2, tag);
    if (origin.step() != SQLITE_DONE) return failed("the origin");
    return {};
}

}  // namespace

Status Store::mergeRunsFrom(const std::string& otherPath, const std::string& tag, int& runsMerged, bool& alreadyMerged) {
    runsMerged = 0;
    alreadyMerged = false;
    if (mode_ != Mode::ReadWrite) return Status::failure(path_ + " is open read-only", ErrorKind::ReadOnly);
    {
        // The other database checked as any database is: readable, intact, this schema.
        Status err;
        auto other = Store::open(otherPath, Mode::ReadOnly, err);
        if (!other) return err;
        if (other->schemaVersion() != kSchemaVersion)
            return Status::failure(otherPath + " has schema version " + std::to_string(other->schemaVersion()) + ", this Seeker " +
                                       std::to_string(kSchemaVersion) + ": open it with this Seeker first",
                                   ErrorKind::Unsupported);
    }
    {
        Stmt seen(db_, "SELECT 1 FROM params WHERE key = 'origin' AND value = ?1 LIMIT 1");
        seen.bind(1, tag);
        if (seen.step() == SQLITE_ROW) {
            alreadyMerged = true;
            return {};
        }
    }
    Stmt attach(db_, "ATTACH DATABASE ?1 AS other");
    attach.bind(1, otherPath);
    if (attach.step() != SQLITE_DONE) return fail("attaching the database to merge");
    Status st = inTransaction([&]() -> Status {
        if (Status s =
                exec("INSERT INTO main.scenarios (hash, name, content, created_at) SELECT hash, name, content, created_at FROM other.scenarios "
                     "WHERE true ON CONFLICT (hash) DO NOTHING");
            !s)
            return s;
        std::vector<int64_t> ids;
        Stmt q(db_, "SELECT id FROM other.runs ORDER BY id");
        while (q.step() == SQLITE_ROW) ids.push_back(q.i64(0));
        for (int64_t id : ids) {
            int64_t newId = 0;
            if (Status s = copyRun(db_, id, tag, newId); !s) return s;
            ++runsMerged;
        }
        return {};
    });
    sqlite3_exec(db_, "DETACH DATABASE other", nullptr, nullptr, nullptr);
    if (!st) runsMerged = 0;
    return st;
}

std::vector<RunRecord> Store::runs(Status* error) const {
    std::vector<RunRecord> out;
    Stmt q(db_, (std::string(kRunColumns) + "ORDER BY r.id").c_str());
    int rc;
    while ((rc = q.step()) == SQLITE_ROW) out.push_back(readRun(q));
    if (rc != SQLITE_DONE && error) *error = Status::failure(path_ + ": reading runs: " + explain(db_, rc), errorKindOf(rc));
    return out;
}

std::optional<RunRecord> Store::run(int64_t id, Status* error) const {
    Stmt q(db_, (std::string(kRunColumns) + "WHERE r.id = ?1").c_str());
    q.bind(1, id);
    const int rc = q.step();
    if (rc == SQLITE_ROW) return readRun(q);
    if (rc != SQLITE_DONE && error) *error = Status::failure(path_ + ": reading run: " + explain(db_, rc), errorKindOf(rc));
    return std::nullopt;
}

std::vector<EpisodeRecord> Store::episodes(int64_t runId) const {
    std::vector<EpisodeRecord> out;
    Stmt q(db_, "SELECT id, run_id, planner, episode_index, seed, metrics FROM episodes WHERE run_id = ?1 ORDER BY planner, episode_index");
    q.bind(1, runId);
    while (q.step() == SQLITE_ROW) {
        EpisodeRecord e;
        e.id = q.i64(0);
        e.runId = q.i64(1);
        e.planner = q.text(2);
        e.index = int(q.i64(3));
        e.seed = q.i64(4);
        e.metrics = q.text(5);
        out.push_back(std::move(e));
    }
    return out;
}

std::optional<std::string> Store::trajectory(int64_t episodeId) const {
    Stmt q(db_, "SELECT data FROM trajectories WHERE episode_id = ?1");
    q.bind(1, episodeId);
    if (q.step() == SQLITE_ROW) return q.text(0);
    return std::nullopt;
}

std::vector<MetricPoint> Store::metricSeries(int64_t runId, const std::string& key) const {
    std::vector<MetricPoint> out;
    Stmt q(db_, "SELECT step, value, special FROM metric_series WHERE run_id = ?1 AND key = ?2 ORDER BY step");
    q.bind(1, runId).bind(2, key);
    while (q.step() == SQLITE_ROW) {
        double v = q.f64(1);
        if (q.isNull(1)) {
            const std::string sp = q.text(2);
            v = sp == "inf" ? INFINITY : sp == "-inf" ? -INFINITY : NAN;
        }
        out.push_back({q.i64(0), v});
    }
    return out;
}

std::vector<std::string> Store::metricKeys(int64_t runId) const {
    std::vector<std::string> out;
    Stmt q(db_, "SELECT DISTINCT key FROM metric_series WHERE run_id = ?1 ORDER BY key");
    q.bind(1, runId);
    while (q.step() == SQLITE_ROW) out.push_back(q.text(0));
    return out;
}

std::map<std::string, std::string> Store::params(int64_t runId) const {
    std::map<std::string, std::string> out;
    Stmt q(db_, "SELECT key, value FROM params WHERE run_id = ?1");
    q.bind(1, runId);
    while (q.step() == SQLITE_ROW) out[q.text(0)] = q.text(1);
    return out;
}

std::optional<std::string> Store::scenarioContent(int64_t scenarioId) const {
    Stmt q(db_, "SELECT content FROM scenarios WHERE id = ?1");
    q.bind(1, scenarioId);
    if (q.step() == SQLITE_ROW) return q.text(0);
    return std::nullopt;
}

Status Store::saveToLibrary(const std::string& name, const std::string& hash, const std::string& content, const std::string& thumbnail, int64_t& id) {
    if (name.empty()) return Status::failure(path_ + ": a library entry needs a name", ErrorKind::BadInput);
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT INTO scenarios (hash, name, content) VALUES (?1, ?2, ?3) ON CONFLICT (hash) DO NOTHING");
        ins.bind(1, hash).bind(2, name).bind(3, content);
        if (ins.step() != SQLITE_DONE) return fail("saving the scenario");
        Stmt up(db_,
                "INSERT INTO library (name, scenario_id, thumbnail) SELECT ?1, id, ?2 FROM scenarios WHERE hash = ?3 "
                "ON CONFLICT (name) DO UPDATE SET scenario_id = excluded.scenario_id, thumbnail = excluded.thumbnail, "
                "modified_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now')");
        up.bind(1, name).bindBlob(2, thumbnail).bind(3, hash);
        if (up.step() != SQLITE_DONE) return fail("saving into the library");
        Stmt q(db_, "SELECT id FROM library WHERE name = ?1");
        q.bind(1, name);
        if (q.step() != SQLITE_ROW) return fail("finding the library entry");
        id = q.i64(0);
        return {};
    });
}

std::vector<LibraryEntry> Store::library(const std::string& nameFilter) const {
    std::vector<LibraryEntry> out;
    Stmt q(db_,
           "SELECT l.id, l.name, l.scenario_id, s.hash, l.created_at, l.modified_at, l.thumbnail FROM library l "
           "JOIN scenarios s ON s.id = l.scenario_id WHERE l.name LIKE ?1 ESCAPE '\\' ORDER BY l.name COLLATE NOCASE");
    std::string like = "%";
    for (char c : nameFilter) {
        if (c == '%' || c == '_' || c == '\\') like += '\\';
        like += c;
    }
    like += "%";
    q.bind(1, like);
    while (q.step() == SQLITE_ROW) {
        LibraryEntry e;
        e.id = q.i64(0);
        e.name = q.text(1);
        e.scenarioId = q.i64(2);
        e.hash = q.text(3);
        e.createdAt = q.text(4);
        e.modifiedAt = q.text(5);
        e.thumbnail = q.blob(6);
        out.push_back(std::move(e));
    }
    return out;
}

std::optional<std::string> Store::libraryContent(int64_t entryId) const {
    Stmt q(db_, "SELECT s.content FROM library l JOIN scenarios s ON s.id = l.scenario_id WHERE l.id = ?1");
    q.bind(1, entryId);
    if (q.step() == SQLITE_ROW) return q.text(0);
    return std::nullopt;
}

Status Store::renameLibraryEntry(int64_t entryId, const std::string& name) {
    if (name.empty()) return Status::failure(path_ + ": a library entry needs a name", ErrorKind::BadInput);
    return inTransaction([&]() -> Status {
        Stmt up(db_, "UPDATE library SET name = ?1, modified_at = strftime('%Y-%m-%dT%H:%M:%fZ', 'now') WHERE id = ?2");
        up.bind(1, name).bind(2, entryId);
        if (up.step() != SQLITE_DONE) {
            if ((sqlite3_extended_errcode(db_) & 0xff) == SQLITE_CONSTRAINT)
                return Status::failure("a scenario named \"" + name + "\" is already in the library", ErrorKind::BadInput);
            return fail("renaming");
        }
        if (sqlite3_changes(db_) == 0) return Status::failure("no library entry " + std::to_string(entryId), ErrorKind::NotFound);
        return {};
    });
}

Status Store::duplicateLibraryEntry(int64_t entryId, const std::string& name, int64_t& newId) {
    return inTransaction([&]() -> Status {
        Stmt ins(db_, "INSERT INTO library (name, scenario_id, thumbnail) SELECT ?1, scenario_id, thumbnail FROM library WHERE id = ?2");
        ins.bind(1, name).bind(2, entryId);
        if (ins.step() != SQLITE_DONE) {
            if ((sqlite3_extended_errcode(db_) & 0xff) == SQLITE_CONSTRAINT)
                return Status::failure("a scenario named \"" + name + "\" is already in the library", ErrorKind::BadInput);
            return fail("duplicating");
        }
        if (sqlite3_changes(db_) == 0) return Status::failure("no library entry " + std::to_string(entryId), ErrorKind::NotFound);
        newId = sqlite3_last_insert_rowid(db_);
        return {};
    });
}

Status Store::setMeta(const std::string& key, const std::string& value) {
    return inTransaction([&]() -> Status {
        Stmt q(db_, "INSERT INTO meta (key, value) VALUES (?1, ?2) ON CONFLICT(key) DO UPDATE SET value = excluded.value");
        q.bind(1, key).bind(2, value);
        if (q.step() != SQLITE_DONE) return fail("recording a fact about the database");
        return {};
    });
}

std::optional<std::string> Store::meta(const std::string& key) const {
    Stmt q(db_, "SELECT value FROM meta WHERE key = ?1");
    q.bind(1, key);
    if (q.step() != SQLITE_ROW) return std::nullopt;
    return q.text(0);
}

Status Store::deleteLibraryEntry(int64_t entryId) {
    // The scenario's content stays: runs may refer to it, and undo can put the entry back.
    return inTransaction([&]() -> Status {
        Stmt del(db_, "DELETE FROM library WHERE id = ?1");
        del.bind(1, entryId);
        if (del.step() != SQLITE_DONE) return fail("deleting");
        return {};
    });
}

std::vector<ArtifactRecord> Store::artifacts(int64_t runId) const {
    std::vector<ArtifactRecord> out;
    Stmt q(db_, "SELECT kind, path, sha256, created_at FROM artifacts WHERE run_id = ?1 ORDER BY id");
    q.bind(1, runId);
    while (q.step() == SQLITE_ROW) out.push_back({q.text(0), q.text(1), q.text(2), q.text(3)});
    return out;
}

std::string Store::integrityCheck() const {
    Stmt q(db_, "PRAGMA integrity_check");
    std::string out;
    while (q.step() == SQLITE_ROW) out += (out.empty() ? "" : "; ") + q.text(0);
    return out;
}

}  // namespace seeker
