#pragma once
// The results store: one SQLite database (C API). Foreign keys on, WAL journal, every write
// in a transaction, non-finite numbers stored explicitly. The schema is versioned with
// PRAGMA user_version and brought up to date by ordered migrations; a database from a newer
// Seeker is refused and left untouched. One Store per thread: a writer and any number of
// readers (each with its own Store) can work on one file at once.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "store/records.h"

struct sqlite3;
struct sqlite3_stmt;

namespace seeker {

struct RunRecord {
    int64_t id = 0;
    std::string kind;    // kRunKindNames (store/records.h): as stored, a later Seeker's kind included
    std::string status;  // running, completed, failed, cancelled, interrupted
    int64_t scenarioId = 0;
    std::string scenarioName;
    int64_t seed = 0;
    std::string startedAt, finishedAt;
    std::string programVersion;
    std::string config;  // JSON
    std::string message;
    std::string label;
    bool is(RunKind k) const { return kind == runKindName(k); }
    bool is(RunStatus s) const { return status == runStatusName(s); }
};

struct EpisodeRecord {
    int64_t id = 0;
    int64_t runId = 0;
    std::string planner;
    int index = 0;
    int64_t seed = 0;
    std::string metrics;  // JSON, non-finite values as "nan", "inf", "-inf"
};

struct LibraryEntry {
    int64_t id = 0;
    std::string name;
    int64_t scenarioId = 0;
    std::string hash;
    std::string createdAt, modifiedAt;
    std::string thumbnail;  // PNG bytes, may be empty
};

struct ArtifactRecord {
    std::string kind, path, sha256, createdAt;
};

struct MetricPoint {
    int64_t step;
    double value;
};

class Store {
public:
    enum class Mode { ReadWrite, ReadOnly };

    // The default database: $XDG_DATA_HOME/seeker/seeker.db, else ~/.local/share/seeker/seeker.db.
    static std::string defaultPath();
    static std::string sqliteVersion();

    // Opens (creating it and its directory in ReadWrite mode), checks it (quick_check),
    // migrates it, and marks runs whose process died as interrupted. nullptr with a message
    // naming the file, and its kind, when it cannot.
    static std::unique_ptr<Store> open(const std::string& path, Mode mode, Status& error);

    ~Store();
    Store(const Store&) = delete;
    Store& operator=(const Store&) = delete;

    static constexpr int kSchemaVersion = 6;
    // SQL of each migration: entry k brings user_version k to k + 1.
    static const std::vector<const char*>& migrations();

    const std::string& path() const { return path_; }
    int schemaVersion() const;

    // Writes. Each is one transaction: it happens whole or not at all.
    Status upsertScenario(const std::string& name, const std::string& hash, const std::string& content, int64_t& id);
    Status beginRun(RunKind kind, int64_t scenarioId, int64_t seed, const std::string& configJson, int64_t& runId);
    Status finishRun(int64_t runId, RunStatus status, const std::string& message = {});
    Status setParams(int64_t runId, const std::map<std::string, std::string>& params);
    // A batch of points of one series (one transaction for the batch).
    Status appendMetrics(int64_t runId, const std::string& key, const std::vector<MetricPoint>& points);
    Status appendMetrics(int64_t runId, Series key, const std::vector<MetricPoint>& points) { return appendMetrics(runId, seriesName(key), points); }
    Status addEpisode(int64_t runId, const std::string& planner, int index, int64_t seed, const std::string& metricsJson,
                      const std::string& trajectoryJson, int64_t& episodeId);
    Status addArtifact(int64_t runId, const std::string& kind, const std::string& path, const std::string& sha256);

    // Copies every run of the database at otherPath (made by this Seeker: the same schema) into
    // this one, in one transaction: scenarios (by hash), runs with their params, metric series,
    // episodes, trajectories and artifacts, each run tagged with the param `origin` = tag. Nothing
    // is copied when a run tagged so is here already (alreadyMerged then true).
    Status mergeRunsFrom(const std::string& otherPath, const std::string& tag, int& runsMerged, bool& alreadyMerged);

    // Reads.
    // A read that fails sets *error (the store's kind); a run that is not there is nullopt with
    // error untouched.
    std::vector<RunRecord> runs(Status* error = nullptr) const;
    std::optional<RunRecord> run(int64_t id, Status* error = nullptr) const;
    std::vector<EpisodeRecord> episodes(int64_t runId) const;
    std::optional<std::string> trajectory(int64_t episodeId) const;
    std::vector<MetricPoint> metricSeries(int64_t runId, const std::string& key) const;
    std::vector<MetricPoint> metricSeries(int64_t runId, Series key) const { return metricSeries(runId, seriesName(key)); }
    std::vector<std::string> metricKeys(int64_t runId) const;
    std::map<std::string, std::string> params(int64_t runId) const;
    std::optional<std::string> scenarioContent(int64_t scenarioId) const;
    std::vector<ArtifactRecord> artifacts(int64_t runId) const;

    // The scenario library: named entries (unique names) over stored scenarios.
    Status saveToLibrary(const std::string& name, const std::string& hash, const std::string& content, const std::string& thumbnailPng,
                         int64_t& entryId);
    std::vector<LibraryEntry> library(const std::string& nameFilter = {}) const;
    std::optional<std::string> libraryContent(int64_t entryId) const;
    Status renameLibraryEntry(int64_t entryId, const std::string& name);
    Status duplicateLibraryEntry(int64_t entryId, const std::string& name, int64_t& newId);
    Status deleteLibraryEntry(int64_t entryId);

    // Facts about the database itself, by key (schema 5): e.g. "examples_added".
    Status setMeta(const std::string& key, const std::string& value);
    std::optional<std::string> meta(const std::string& key) const;

    // The integrity check's verdict: "ok" or SQLite's list of problems.
    std::string integrityCheck() const;
    sqlite3* handle() const { return db_; }

private:
    Store(sqlite3* db, std::string path, Mode mode) : db_(db), path_(std::move(path)), mode_(mode) {}
    Status exec(const char* sql);
    Status inTransaction(const std::function<Status()>& body);
    Status fail(const char* what) const;
    // Store::open's phases once the file is open: the schema brought up to this Seeker's, in one
    // transaction per version, and runs whose recording process is gone marked interrupted.
    Status upgradeFrom(int version);
    void interruptDeadRuns();

    sqlite3* db_;
    std::string path_;
    Mode mode_;
};

// Encodes a double for JSON text columns: finite numbers as numbers, others as "nan"/"inf"/"-inf".
std::string encodeNumberJson(double v);

}  // namespace seeker
