#include "asekit/study/executor.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "asekit/core/error.hpp"
#include "asekit/io/text_fields.hpp"

#ifdef ASE_HAVE_MPI
#include <mpi.h>
#endif

namespace ase {

namespace {

struct Outcome {
  std::vector<std::string> values;
  std::string error;
};

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

Outcome execute(const StudyCaseFunction& fn, std::size_t k, std::size_t ncols) {
  Outcome o;
  try {
    o.values = fn(k);
    if (o.values.size() != ncols) {
      o.error = "the case gave " + std::to_string(o.values.size()) + " results, expected " +
                std::to_string(ncols);
      o.values.clear();
    }
  } catch (const std::exception& e) {
    o.error = *e.what() ? e.what() : "error";
  } catch (...) {
    o.error = "unknown exception";
  }
  o.error = one_line(o.error);
  for (auto& v : o.values) v = one_line(v);
  return o;
}

bool json_number(const std::string& s) {
  static const std::regex re(R"(-?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?)");
  return std::regex_match(s, re);
}

std::string json_value(const std::string& s) { return json_number(s) ? s : json_quote(s); }

void write_all(int fd, const std::string& text, const std::filesystem::path& file, bool sync) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0)
      throw InputError(file.string() + ": cannot write the table: " + std::strerror(errno));
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (sync) ::fdatasync(fd);
}

std::string read_all(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Case number of a row: the CSV's first field, or the JSON line's leading {"case":N.
bool row_case(const std::string& line, bool json, std::size_t& number) {
  std::size_t start = 0;
  if (json) {
    const std::string lead = "{\"case\":";
    if (line.compare(0, lead.size(), lead) != 0) return false;
    start = lead.size();
  }
  std::size_t end = start;
  while (end < line.size() && line[end] >= '0' && line[end] <= '9') ++end;
  if (end == start || end >= line.size() || line[end] != ',') return false;
  number = std::stoull(line.substr(start, end - start));
  return true;
}

// Opens one table for writing. On resume, returns how many complete rows of the expected
// sequence `order` (case numbers) it holds and their byte offsets; fresh tables get the header.
struct TableFile {
  std::filesystem::path path;
  bool json = false;
  int fd = -1;
  std::vector<std::size_t> row_end;  // byte offset after row i (resume)
  std::size_t header_end = 0;
  std::vector<bool> row_failed;
};

void scan(TableFile& t, const std::string& header, const std::vector<std::size_t>& order) {
  const std::string text = read_all(t.path);
  const std::string f = t.path.string();
  std::size_t pos = 0;
  if (!t.json) {
    const std::size_t nl = text.find('\n');
    if (nl == std::string::npos) return;  // no complete header: start again
    if (text.substr(0, nl) != header)
      throw InputError(f + ": the table to resume has another header ('" + text.substr(0, nl) +
                       "'; this study writes '" + header + "')");
    pos = t.header_end = nl + 1;
  }
  std::vector<std::string> fields;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // a row cut short: dropped and run again
    const std::string line = text.substr(pos, nl - pos);
    const std::size_t i = t.row_end.size();
    std::size_t number = 0;
    if (!row_case(line, t.json, number) || i >= order.size() || number != order[i] + 1)
      throw InputError(f + ": row " + std::to_string(i + 1) +
                       " of the table to resume is not case " +
                       (i < order.size() ? std::to_string(order[i] + 1) : std::string("(none)")) +
                       " of this study (another study, shard or edited file?)");
    bool failed = false;
    if (t.json) {
      failed = line.find(",\"error\":\"\"}") == std::string::npos;
    } else {
      split_csv_line(line, fields);
      failed = !fields.back().empty();
    }
    t.row_failed.push_back(failed);
    pos = nl + 1;
    t.row_end.push_back(pos);
  }
}

class TableWriter {
 public:
  TableWriter(const CaseTable& cases, const StudyRunOptions& o, std::vector<std::size_t> order)
      : cases_(cases), o_(o), order_(std::move(order)) {
    header_ = study_csv_header(cases, o.result_columns);
    files_.emplace_back();
    files_.back().path = o.csv;
    if (!o.jsonl.empty()) {
      files_.emplace_back();
      files_.back().path = o.jsonl;
      files_.back().json = true;
    }
    std::size_t keep = order_.size();
    for (auto& t : files_) {
      if (o.resume && std::filesystem::exists(t.path)) scan(t, header_, order_);
      keep = std::min(keep, t.row_end.size());
    }
    for (auto& t : files_) {
      const bool fresh =
          !o.resume || !std::filesystem::exists(t.path) || (!t.json && t.header_end == 0);
      t.fd = ::open(t.path.c_str(), O_WRONLY | O_CREAT | (fresh ? O_TRUNC : 0) | O_APPEND, 0644);
      if (t.fd < 0)
        throw InputError(t.path.string() + ": cannot open the table: " + std::strerror(errno));
      if (fresh) {
        if (!t.json) write_all(t.fd, header_ + "\n", t.path, o.sync);
      } else {
        const std::size_t end = keep == 0 ? t.header_end : t.row_end[keep - 1];
        if (::ftruncate(t.fd, static_cast<off_t>(end)) != 0)
          throw InputError(t.path.string() + ": cannot truncate: " + std::strerror(errno));
      }
    }
    next_ = resumed_ = keep;
    for (std::size_t i = 0; i < keep; ++i) resumed_failed_ += files_[0].row_failed[i] ? 1 : 0;
  }
  ~TableWriter() {
    for (auto& t : files_)
      if (t.fd >= 0) ::close(t.fd);
  }
  TableWriter(const TableWriter&) = delete;
  TableWriter& operator=(const TableWriter&) = delete;

  std::size_t resumed() const { return resumed_; }
  std::size_t resumed_failed() const { return resumed_failed_; }
  const std::vector<std::size_t>& order() const { return order_; }

  // Position `pos` of the order has finished; writes every row that is now contiguous.
  void submit(std::size_t pos, Outcome o) {
    pending_.emplace(pos, std::move(o));
    while (!pending_.empty() && pending_.begin()->first == next_) {
      write_row(order_[next_], pending_.begin()->second);
      pending_.erase(pending_.begin());
      ++next_;
    }
  }

 private:
  void write_row(std::size_t k, const Outcome& o) {
    const auto& params = cases_.cases[k];
    const auto& cols = o_.result_columns;
    std::string csv = std::to_string(k + 1);
    std::string js = "{\"case\":" + std::to_string(k + 1);
    for (std::size_t i = 0; i < params.size(); ++i) {
      csv += ',' + csv_quote(params[i]);
      js += ',' + json_quote(cases_.names[i]) + ':' + json_value(params[i]);
    }
    for (std::size_t i = 0; i < cols.size(); ++i) {
      const std::string v = o.error.empty() ? o.values[i] : "";
      csv += ',' + csv_quote(v);
      js += ',' + json_quote(cols[i]) + ':' + (o.error.empty() ? json_value(v) : "null");
    }
    csv += ',' + csv_quote(o.error) + '\n';
    js += ",\"error\":" + json_quote(o.error) + "}\n";
    write_all(files_[0].fd, csv, files_[0].path, o_.sync);
    if (files_.size() > 1) write_all(files_[1].fd, js, files_[1].path, o_.sync);
  }

  const CaseTable& cases_;
  const StudyRunOptions& o_;
  std::vector<std::size_t> order_;
  std::string header_;
  std::vector<TableFile> files_;
  std::map<std::size_t, Outcome> pending_;
  std::size_t next_ = 0, resumed_ = 0, resumed_failed_ = 0;
};

void check_options(const CaseTable& cases, const StudyRunOptions& o) {
  if (o.csv.empty()) throw InputError("study: no CSV table given to write");
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards)
    throw InputError("study: shard " + std::to_string(o.shard) + "/" + std::to_string(o.shards) +
                     " (expected K/N with 1 <= K <= N)");
  if (o.threads < 0) throw InputError("study: threads must be >= 0");
  if (cases.size() == 0) throw InputError("study: zero cases");
  for (const auto& c : o.result_columns)
    if (cases.has(c) || c == "case" || c == "error")
      throw InputError("study: result column '" + c + "' repeats a parameter or reserved name");
}

struct Tracker {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  StudyProgress p;
  void report(const StudyRunOptions& o) {
    p.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    p.remaining_s = p.done > 0 ? p.elapsed_s / static_cast<double>(p.done) *
                                     static_cast<double>(p.total - p.done)
                               : 0.0;
    if (o.progress) o.progress(p);
  }
};

}  // namespace

std::string study_csv_header(const CaseTable& cases, const std::vector<std::string>& results) {
  std::string h = "case";
  for (const auto& n : cases.names) h += ',' + csv_quote(n);
  for (const auto& n : results) h += ',' + csv_quote(n);
  return h + ",error";
}

StudySummary run_study(const CaseTable& cases, const StudyCaseFunction& run_case,
                       const StudyRunOptions& o) {
  check_options(cases, o);
  std::vector<std::size_t> order;
  for (std::size_t k = static_cast<std::size_t>(o.shard - 1); k < cases.size();
       k += static_cast<std::size_t>(o.shards))
    order.push_back(k);
  TableWriter writer(cases, o, order);
  StudySummary s;
  s.cases = order.size();
  s.resumed = writer.resumed();
  s.failed = writer.resumed_failed();
  const std::size_t todo = order.size() - s.resumed;
  Tracker tr;
  tr.p.total = todo;
  std::mutex m;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::exception_ptr write_error;
  auto worker = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= todo) break;
      {
        std::lock_guard<std::mutex> lock(m);
        ++tr.p.running;
      }
      Outcome out = execute(run_case, order[s.resumed + i], o.result_columns.size());
      std::lock_guard<std::mutex> lock(m);
      --tr.p.running;
      ++tr.p.done;
      if (!out.error.empty()) {
        ++tr.p.failed;
        if (o.fail_fast) stop = true;
      }
      try {
        writer.submit(s.resumed + i, std::move(out));
      } catch (...) {
        write_error = std::current_exception();
        stop = true;
      }
      tr.report(o);
    }
  };
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t nt =
      std::min<std::size_t>(o.threads == 0 ? hw : o.threads, std::max<std::size_t>(todo, 1));
  if (nt <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < nt; ++t) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (write_error) std::rethrow_exception(write_error);
  s.ran = tr.p.done;
  s.failed += tr.p.failed;
  s.stopped = stop && s.resumed + s.ran < s.cases;
  return s;
}

void merge_study_tables(const std::vector<std::filesystem::path>& inputs,
                        const std::filesystem::path& output) {
  if (inputs.empty()) throw InputError("merge: no tables given");
  const bool json = output.extension() == ".jsonl";
  std::string header;
  std::map<std::size_t, std::string> rows;
  for (const auto& in : inputs) {
    if (!std::filesystem::exists(in)) throw InputError(in.string() + ": no such table");
    const std::string text = read_all(in);
    std::size_t pos = 0;
    if (!json) {
      const std::size_t nl = text.find('\n');
      const std::string h = text.substr(0, nl);
      if (nl == std::string::npos) throw InputError(in.string() + ": no header line");
      if (header.empty()) header = h;
      if (h != header)
        throw InputError(in.string() + ": header '" + h + "' differs from '" + header + "' of " +
                         inputs.front().string());
      pos = nl + 1;
    }
    int line = json ? 0 : 1;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      ++line;
      if (nl == std::string::npos)
        throw InputError(in.string() + ": line " + std::to_string(line) +
                         " is cut short (resume that shard first)");
      const std::string row = text.substr(pos, nl - pos + 1);
      std::size_t k = 0;
      if (!row_case(row, json, k))
        throw InputError(in.string() + ": line " + std::to_string(line) + ": no case number");
      if (!rows.emplace(k, row).second)
        throw InputError(in.string() + ": case " + std::to_string(k) +
                         " is also in another table (shards overlap)");
      pos = nl + 1;
    }
  }
  const std::filesystem::path tmp = output.string() + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(output.string() + ": cannot write");
    if (!json) out << header << '\n';
    for (const auto& [k, r] : rows) out << r;
    out.flush();
    if (!out) throw InputError(output.string() + ": cannot write");
  }
  std::filesystem::rename(tmp, output);
}

// ---- MPI ------------------------------------------------------------------------------------

#ifdef ASE_HAVE_MPI
namespace {
constexpr int kReady = 1, kTask = 2, kResult = 3, kStop = 4;

void put(std::string& b, const std::string& s) {
  const std::uint64_t n = s.size();
  b.append(reinterpret_cast<const char*>(&n), sizeof n);
  b += s;
}
std::string get(const std::vector<char>& b, std::size_t& at) {
  std::uint64_t n = 0;
  std::memcpy(&n, b.data() + at, sizeof n);
  at += sizeof n;
  std::string s(b.data() + at, n);
  at += n;
  return s;
}

std::vector<char> receive(int source, int& tag, int& from) {
  MPI_Status st;
  MPI_Probe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
  int n = 0;
  MPI_Get_count(&st, MPI_BYTE, &n);
  std::vector<char> buf(static_cast<std::size_t>(n));
  MPI_Recv(buf.data(), n, MPI_BYTE, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  tag = st.MPI_TAG;
  from = st.MPI_SOURCE;
  return buf;
}
}  // namespace

bool StudyMpi::available() { return true; }

StudyMpi::StudyMpi(int& argc, char**& argv) {
  // Started by mpirun (Open MPI, or a PMI/PMIx launcher)? Otherwise stay a plain process.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK"))
    return;
  int flag = 0;
  MPI_Initialized(&flag);
  if (!flag) {
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    initialised_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

StudyMpi::~StudyMpi() {
  if (initialised_) MPI_Finalize();
}

StudySummary run_study_mpi(const StudyMpi& mpi, const CaseTable& cases,
                           const StudyCaseFunction& run_case, const StudyRunOptions& options) {
  if (mpi.size() == 1) return run_study(cases, run_case, options);
  StudyRunOptions o = options;
  o.shard = o.shards = 1;
  std::uint64_t summary[5] = {0, 0, 0, 0, 0};
  if (mpi.rank() == 0) {
    std::string error;
    std::unique_ptr<TableWriter> writer;
    std::vector<std::size_t> order(cases.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    try {
      check_options(cases, o);
      writer = std::make_unique<TableWriter>(cases, o, order);
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::uint64_t len = error.size();
    MPI_Bcast(&len, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    if (len > 0) {
      MPI_Bcast(error.data(), static_cast<int>(len), MPI_CHAR, 0, MPI_COMM_WORLD);
      throw InputError(error);
    }
    std::size_t next = writer->resumed();
    bool stop = false;
    int active = mpi.size() - 1;
    Tracker tr;
    tr.p.total = cases.size() - writer->resumed();
    while (active > 0) {
      int tag = 0, from = 0;
      const std::vector<char> buf = receive(MPI_ANY_SOURCE, tag, from);
      if (tag == kResult) {
        std::size_t at = 0;
        std::uint64_t k = 0;
        std::memcpy(&k, buf.data(), sizeof k);
        at += sizeof k;
        Outcome out;
        out.error = get(buf, at);
        while (at < buf.size()) out.values.push_back(get(buf, at));
        --tr.p.running;
        ++tr.p.done;
        if (!out.error.empty()) {
          ++tr.p.failed;
          if (o.fail_fast) stop = true;
        }
        writer->submit(k, std::move(out));
        tr.report(o);
      }
      if (!stop && next < cases.size()) {
        const std::uint64_t k = next++;
        MPI_Send(&k, sizeof k, MPI_BYTE, from, kTask, MPI_COMM_WORLD);
        ++tr.p.running;
      } else {
        MPI_Send(nullptr, 0, MPI_BYTE, from, kStop, MPI_COMM_WORLD);
        --active;
      }
    }
    summary[0] = cases.size();
    summary[1] = writer->resumed();
    summary[2] = tr.p.done;
    summary[3] = writer->resumed_failed() + tr.p.failed;
    summary[4] = stop && summary[1] + summary[2] < summary[0] ? 1 : 0;
  } else {
    std::uint64_t len = 0;
    MPI_Bcast(&len, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    if (len > 0) {
      std::string error(len, ' ');
      MPI_Bcast(error.data(), static_cast<int>(len), MPI_CHAR, 0, MPI_COMM_WORLD);
      throw InputError(error);
    }
    MPI_Send(nullptr, 0, MPI_BYTE, 0, kReady, MPI_COMM_WORLD);
    for (;;) {
      int tag = 0, from = 0;
      const std::vector<char> buf = receive(0, tag, from);
      if (tag == kStop) break;
      std::uint64_t k = 0;
      std::memcpy(&k, buf.data(), sizeof k);
      const Outcome out = execute(run_case, k, o.result_columns.size());
      std::string msg(reinterpret_cast<const char*>(&k), sizeof k);
      put(msg, out.error);
      for (const auto& v : out.values) put(msg, v);
      MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kResult, MPI_COMM_WORLD);
    }
  }
  MPI_Bcast(summary, 5, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  return StudySummary{summary[0], summary[1], summary[2], summary[3], summary[4] != 0};
}

#else

bool StudyMpi::available() { return false; }
StudyMpi::StudyMpi(int&, char**&) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK"))
    throw InputError(
        "started by mpirun, but asekit was built without MPI (configure with "
        "-DASE_MPI=ON and libopenmpi-dev installed)");
}
StudyMpi::~StudyMpi() = default;
StudySummary run_study_mpi(const StudyMpi&, const CaseTable& cases,
                           const StudyCaseFunction& run_case, const StudyRunOptions& options) {
  return run_study(cases, run_case, options);
}

#endif

}  // namespace ase
