#include "db/ingest.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace vft::db {

namespace fs = std::filesystem;
using nlohmann::json;

IngestReport& IngestReport::operator+=(const IngestReport& o) {
  shards += o.shards;
  runs_added += o.runs_added;
  runs_present += o.runs_present;
  results_added += o.results_added;
  batches += o.batches;
  return *this;
}

namespace {

std::string relative_to(const fs::path& p, const fs::path& base) {
  return fs::absolute(p).lexically_normal().lexically_proximate(base).generic_string();
}

// The statements of one transaction, prepared once per batch.
class BatchWriter {
 public:
  explicit BatchWriter(Database& db)
      : db_(db),
        folder_(db.folder()),
        find_run_(db.connection().prepare("SELECT 1 FROM runs WHERE run_key = ?")),
        add_aircraft_(db.connection().prepare("INSERT OR IGNORE INTO aircraft(name) VALUES (?)")),
        get_aircraft_(db.connection().prepare("SELECT id FROM aircraft WHERE name = ?")),
        add_configuration_(db.connection().prepare(
            "INSERT OR IGNORE INTO configurations(aircraft_id, name, loadout, stores_json, "
            "deflections_json) VALUES (?, ?, ?, ?, ?)")),
        get_configuration_(db.connection().prepare(
            "SELECT id FROM configurations WHERE aircraft_id = ? AND name = ? AND loadout = ? "
            "AND stores_json = ? AND deflections_json = ?")),
        add_store_(db.connection().prepare("INSERT INTO configuration_stores VALUES (?, ?, ?, ?)")),
        add_deflection_(
            db.connection().prepare("INSERT INTO configuration_deflections VALUES (?, ?, ?)")),
        add_mesh_(db.connection().prepare(
            "INSERT OR IGNORE INTO meshes(hash, level, node_count) VALUES (?, ?, ?)")),
        get_mesh_(
            db.connection().prepare("SELECT id, level, node_count FROM meshes WHERE hash = ?")),
        add_case_(db.connection().prepare(
            "INSERT OR IGNORE INTO cases(case_key, kind, configuration_id, mesh_id, mach, "
            "alpha_deg, beta_deg, altitude_m, reynolds, motion_json, solver_options_json, "
            "code_version) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")),
        get_case_(db.connection().prepare("SELECT id FROM cases WHERE case_key = ?")),
        add_run_(db.connection().prepare(
            "INSERT INTO runs(run_key, case_id, status, failure_reason, started_at, "
            "finished_at, wall_time_s, ranks, host, vft_version, git_sha, solver_options_json, "
            "convergence_json, shard_path, ingested_at, is_current) "
            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")),
        add_result_(db.connection().prepare(
            "INSERT INTO results VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)")),
        add_derivative_(
            db.connection().prepare("INSERT INTO dynamic_derivatives VALUES (?, ?, ?, ?, ?)")),
        add_hdf5_(db.connection().prepare("INSERT INTO hdf5_datasets VALUES (?, ?, ?, ?)")),
        best_run_(db.connection().prepare(
            "SELECT id FROM runs WHERE case_id = ? "
            "ORDER BY status = 'ok' DESC, finished_at DESC, run_key DESC LIMIT 1")),
        clear_current_(db.connection().prepare(
            "UPDATE runs SET is_current = 0 WHERE case_id = ? AND is_current = 1 AND id <> ?")),
        set_current_(db.connection().prepare(
            "UPDATE runs SET is_current = 1 WHERE id = ? AND is_current = 0")) {}

  IngestReport write(std::span<const LoadedShard> batch) {
    IngestReport rep;
    rep.batches = 1;
    const std::string now = utc_timestamp_now();
    for (const LoadedShard& ls : batch) {
      ++rep.shards;
      const ResultShard& s = ls.shard;
      const std::string rk = run_key(s);
      find_run_.bind(1, rk);
      const bool present = find_run_.step();
      find_run_.reset();
      if (present) {
        ++rep.runs_present;
        continue;
      }
      const std::string solver_options_json = s.case_info.solver_options.dump();
      const auto [case_id, case_is_new] = case_row(ls, solver_options_json);
      // The first run of a case is its current run; otherwise the best run decides.
      const std::int64_t run_id = add_run(ls, rk, case_id, now, solver_options_json, case_is_new);
      rep.results_added += add_results(s, run_id);
      if (!case_is_new) update_current(case_id);
      ++rep.runs_added;
    }
    return rep;
  }

 private:
  std::int64_t id_of(Statement& get) {
    if (!get.step()) throw std::logic_error("ingest: row vanished inside its transaction");
    const std::int64_t id = get.column_int(0);
    get.reset();
    return id;
  }

  std::int64_t aircraft_row(const std::string& name) {
    if (const auto it = aircraft_ids_.find(name); it != aircraft_ids_.end()) return it->second;
    add_aircraft_.bind(1, name).run();
    get_aircraft_.bind(1, name);
    return aircraft_ids_[name] = id_of(get_aircraft_);
  }

  std::int64_t configuration_row(const ShardConfiguration& c) {
    const std::int64_t aircraft_id = aircraft_row(c.aircraft);
    json stores = json::array();
    for (const auto& s : c.stores) {
      stores.push_back(
          {{"station", s.station}, {"store", s.store}, {"fuel_fraction", s.fuel_fraction}});
    }
    const std::string stores_json = stores.dump();
    const std::string deflections_json = json(c.deflections_deg).dump();
    // Fields joined with a separator no name contains (names are checked printable text).
    std::string cache_key = fmt::format("{}\x1f{}\x1f{}\x1f{}\x1f{}", aircraft_id, c.name,
                                        c.loadout, stores_json, deflections_json);
    if (const auto it = configuration_ids_.find(cache_key); it != configuration_ids_.end()) {
      return it->second;
    }
    add_configuration_.bind(1, aircraft_id)
        .bind(2, c.name)
        .bind(3, c.loadout)
        .bind(4, stores_json)
        .bind(5, deflections_json);
    add_configuration_.step();
    add_configuration_.reset();
    const bool inserted = db_.connection().changes() == 1;
    get_configuration_.bind(1, aircraft_id)
        .bind(2, c.name)
        .bind(3, c.loadout)
        .bind(4, stores_json)
        .bind(5, deflections_json);
    const std::int64_t id = id_of(get_configuration_);
    if (inserted) {
      for (const auto& s : c.stores) {
        add_store_.bind(1, id).bind(2, s.station).bind(3, s.store).bind(4, s.fuel_fraction).run();
      }
      for (const auto& [surface, deg] : c.deflections_deg) {
        add_deflection_.bind(1, id).bind(2, surface).bind(3, deg).run();
      }
    }
    configuration_ids_.emplace(std::move(cache_key), id);
    return id;
  }

  std::int64_t mesh_row(const LoadedShard& ls) {
    const ShardMesh& m = ls.shard.case_info.mesh;
    auto it = meshes_.find(m.hash);
    if (it == meshes_.end()) {
      add_mesh_.bind(1, m.hash).bind(2, m.level).bind(3, m.node_count).run();
      get_mesh_.bind(1, m.hash);
      get_mesh_.step();
      const StoredMesh stored{get_mesh_.column_int(0), get_mesh_.column_int(1),
                              get_mesh_.column_int(2)};
      get_mesh_.reset();
      it = meshes_.emplace(m.hash, stored).first;
    }
    const auto [id, level, nodes] = it->second;
    if (level != m.level || nodes != m.node_count) {
      throw InputError({ls.path.string(), {}, {}, "case.mesh"},
                       fmt::format("mesh {} is stored with level {} and {} nodes, this shard says "
                                   "level {} and {} nodes",
                                   m.hash, level, nodes, m.level, m.node_count));
    }
    return id;
  }

  // The case's row id, and whether this shard created it.
  std::pair<std::int64_t, bool> case_row(const LoadedShard& ls,
                                         const std::string& solver_options_json) {
    const ShardCase& c = ls.shard.case_info;
    get_case_.bind(1, c.key);
    if (get_case_.step()) {
      const std::int64_t id = get_case_.column_int(0);
      get_case_.reset();
      return {id, false};
    }
    get_case_.reset();
    const std::int64_t configuration_id = configuration_row(c.configuration);
    const std::int64_t mesh_id = mesh_row(ls);
    add_case_.bind(1, c.key)
        .bind(2, to_string(c.kind))
        .bind(3, configuration_id)
        .bind(4, mesh_id)
        .bind(5, c.condition.mach)
        .bind(6, c.condition.alpha_deg)
        .bind(7, c.condition.beta_deg)
        .bind(8, c.condition.altitude_m)
        .bind(9, c.condition.reynolds);
    if (c.motion.is_null()) {
      add_case_.bind_null(10);
    } else {
      add_case_.bind(10, c.motion.dump());
    }
    add_case_.bind(11, solver_options_json).bind(12, c.code_version).run();
    // The case was absent a moment ago in this same write transaction, so the insert happened.
    return {db_.connection().last_insert_rowid(), true};
  }

  std::int64_t add_run(const LoadedShard& ls, const std::string& rk, std::int64_t case_id,
                       const std::string& now, const std::string& solver_options_json,
                       bool current) {
    const ShardRun& r = ls.shard.run;
    add_run_.bind(1, rk)
        .bind(2, case_id)
        .bind(3, to_string(r.status))
        .bind(4, r.failure_reason)
        .bind(5, r.started_at)
        .bind(6, r.finished_at)
        .bind(7, r.wall_time_s)
        .bind(8, r.ranks)
        .bind(9, r.host)
        .bind(10, r.vft_version)
        .bind(11, r.git_sha)
        .bind(12, solver_options_json)
        .bind(13, r.convergence.dump())
        .bind(14, relative_path(ls.path))
        .bind(15, now)
        .bind(16, current ? 1 : 0)
        .run();
    const std::int64_t run_id = db_.connection().last_insert_rowid();
    for (const auto& d : ls.shard.derivatives) {
      add_derivative_.bind(1, run_id)
          .bind(2, d.name)
          .bind(3, d.value)
          .bind(4, d.reduced_frequency)
          .bind(5, d.amplitude_deg)
          .run();
    }
    const fs::path shard_folder = ls.path.parent_path();
    for (const auto& h : ls.shard.hdf5) {
      add_hdf5_.bind(1, run_id)
          .bind(2, h.role)
          .bind(3, relative_path(shard_folder / h.file))
          .bind(4, h.dataset)
          .run();
    }
    return run_id;
  }

  void add_result(std::int64_t run_id, const std::string& component, const Coefficients& c,
                  const ReferenceGeometry& g) {
    add_result_.bind(1, run_id)
        .bind(2, component)
        .bind(3, c.CX)
        .bind(4, c.CY)
        .bind(5, c.CZ)
        .bind(6, c.Cl)
        .bind(7, c.Cm)
        .bind(8, c.Cn)
        .bind(9, c.CL)
        .bind(10, c.CD)
        .bind(11, c.CY_wind)
        .bind(12, g.area_m2)
        .bind(13, g.span_m)
        .bind(14, g.chord_m)
        .bind(15, g.moment_reference_m.x())
        .bind(16, g.moment_reference_m.y())
        .bind(17, g.moment_reference_m.z())
        .run();
  }

  std::size_t add_results(const ResultShard& s, std::int64_t run_id) {
    if (!s.results) return 0;
    add_result(run_id, "total", s.results->total, s.results->reference);
    for (const auto& [name, c] : s.results->components) {
      add_result(run_id, name, c, s.results->reference);
    }
    return 1 + s.results->components.size();
  }

  // Path relative to the database folder. fs::absolute asks the kernel for the working directory,
  // so the folder part is worked out once per folder in a batch.
  std::string relative_path(const fs::path& p) {
    const fs::path parent = p.has_parent_path() ? p.parent_path() : fs::path(".");
    auto it = relative_folders_.find(parent.native());
    if (it == relative_folders_.end()) {
      it = relative_folders_.emplace(parent.native(), relative_to(parent, folder_)).first;
    }
    const std::string& folder = it->second;
    const std::string name = p.filename().generic_string();
    if (folder.empty() || folder == ".") return name;
    return folder + "/" + name;
  }

  void update_current(std::int64_t case_id) {
    best_run_.bind(1, case_id);
    const std::int64_t best = id_of(best_run_);
    // Clear first: the partial unique index allows one current run per case at every moment.
    clear_current_.bind(1, case_id).bind(2, best).run();
    set_current_.bind(1, best).run();
  }

  struct StoredMesh {
    std::int64_t id, level, node_count;
  };

  Database& db_;
  fs::path folder_;
  // Rows already looked up in this transaction (the writer lives for one transaction).
  std::map<std::string, std::int64_t> aircraft_ids_;
  std::map<std::string, std::int64_t> configuration_ids_;
  std::map<std::string, StoredMesh> meshes_;
  std::map<std::string, std::string> relative_folders_;
  Statement find_run_, add_aircraft_, get_aircraft_, add_configuration_, get_configuration_,
      add_store_, add_deflection_, add_mesh_, get_mesh_, add_case_, get_case_, add_run_,
      add_result_, add_derivative_, add_hdf5_, best_run_, clear_current_, set_current_;
};

}  // namespace

IngestReport ingest_batch(Database& db, std::span<const LoadedShard> batch) {
  IngestReport rep;
  db.connection().write_transaction([&] {
    // A retried transaction starts over with fresh statements and counts.
    BatchWriter w(db);
    rep = w.write(batch);
  });
  return rep;
}

std::vector<fs::path> find_shard_files(std::span<const fs::path> paths) {
  std::vector<fs::path> files;
  for (const fs::path& p : paths) {
    std::error_code ec;
    const auto st = fs::status(p, ec);
    if (ec || !fs::exists(st)) {
      throw InputError({p.string(), {}, {}, {}}, "no such shard file or folder");
    }
    if (fs::is_directory(st)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.size() > 11 &&
            name.compare(name.size() - 11, 11, ".shard.json") == 0) {
          files.push_back(e.path());
        }
      }
    } else {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  files.erase(std::unique(files.begin(), files.end()), files.end());
  return files;
}

IngestReport ingest_files(Database& db, std::span<const fs::path> files, std::size_t batch_size,
                          const std::function<void(const IngestReport&)>& progress) {
  if (batch_size == 0) throw std::invalid_argument("ingest: the batch size must be at least 1");
  IngestReport total;
  std::vector<LoadedShard> batch;
  batch.reserve(std::min(batch_size, files.size()));
  for (std::size_t i = 0; i < files.size(); i += batch_size) {
    batch.clear();
    // Shards are read before the transaction so that the write lock is held only for writing.
    for (std::size_t k = i; k < std::min(files.size(), i + batch_size); ++k) {
      batch.push_back({files[k], read_result_shard(files[k])});
    }
    total += ingest_batch(db, batch);
    if (progress) progress(total);
  }
  return total;
}

}  // namespace vft::db
