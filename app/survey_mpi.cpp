// The survey over MPI. Rank 0 owns everything that touches the output: it reads the scene and BSP
// tree, checks the directory (resume or refuse), broadcasts the scene's and tree's bytes with the
// plan, keeps the work queue, appends every record to the journal and finalizes. Every rank (rank 0
// too) runs worker threads; only each process's main thread calls MPI (MPI_THREAD_FUNNELED), polling
// with short sleeps so that waiting never spins a core the workers need.
//
// Messages (MPI_COMM_WORLD, rank r > 0 with rank 0):
//   r -> 0  kTagRequest  u64: the threads of r (the chunk is sized for them)
//   0 -> r  kTagChunk    u64[]: view indices; none: no more work
//   r -> 0  kTagRecords  u64 records, u64 failed, then the records' lines (each with '\n')
//   r -> 0  kTagDone     u64 views run by r: sent once, after r's last records
// A rank that dies takes the job with it (mpirun ends the others); the journal keeps what reached
// rank 0, and running the same command again resumes from there.
#include "app/survey_mpi.hpp"

#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <fmt/format.h>
#include <mutex>
#include <tbb/info.h>
#include <thread>

#include <sightline/error.hpp>
#include <sightline/renderer.hpp>

#include "app/progress_bar.hpp"
#include "app/render_flags.hpp"
#include "app/usage_error.hpp"
#include "core/clock.hpp"
#include "survey/journal.hpp"
#include "survey/survey_dir.hpp"
#include "survey/view_set.hpp"
#include "survey/work_queue.hpp"
#include "survey/worker_pool.hpp"

namespace sightline::app {
namespace {

using survey::ViewRecord;

enum Tag : int { kTagRequest = 1, kTagChunk = 2, kTagRecords = 3, kTagDone = 4 };

// The polling loops' sleep when nothing arrived: doubling from 50 us to 2 ms, back to the start
// on any message. Requests are made ahead of need, so the longer sleeps cost no worker any time,
// and an idle loop wakes 500 times a second rather than thousands (on the cores the workers use).
class Backoff {
 public:
  void idle() {
    std::this_thread::sleep_for(sleep_);
    sleep_ = std::min(2 * sleep_, std::chrono::microseconds(2000));
  }
  void busy() { sleep_ = std::chrono::microseconds(50); }

 private:
  std::chrono::microseconds sleep_{50};
};

void check_mpi(int rc, const char* what) {
  if (rc != MPI_SUCCESS) {
    char text[MPI_MAX_ERROR_STRING];
    int length = 0;
    MPI_Error_string(rc, text, &length);
    throw Error(ErrorKind::FileIo, "MPI",
                fmt::format("{} failed: {}", what, std::string(text, static_cast<std::size_t>(length))));
  }
}

// OpenMPI's blocking calls spin; on a machine whose cores run the workers that would take one of
// them, so every wait here tests and sleeps instead.
void wait_politely(MPI_Request& request) {
  Backoff backoff;
  for (int done = 0;;) {
    check_mpi(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    backoff.idle();
  }
}

void broadcast_bytes(std::vector<std::uint8_t>& bytes, int rank) {
  std::uint64_t size = bytes.size();
  MPI_Request request;
  check_mpi(MPI_Ibcast(&size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
  wait_politely(request);
  if (rank != 0) bytes.resize(size);
  constexpr std::uint64_t kPiece = std::uint64_t{1} << 30;  // counts are int
  for (std::uint64_t at = 0; at < size; at += kPiece) {
    const int n = static_cast<int>(std::min(kPiece, size - at));
    check_mpi(MPI_Ibcast(bytes.data() + at, n, MPI_BYTE, 0, MPI_COMM_WORLD, &request), "MPI_Ibcast");
    wait_politely(request);
  }
}

std::vector<std::uint8_t> to_bytes(const std::string& s) { return {s.begin(), s.end()}; }
std::string to_string(const std::vector<std::uint8_t>& b) { return {b.begin(), b.end()}; }

void put_u64(std::string& out, std::uint64_t v) { out.append(reinterpret_cast<const char*>(&v), 8); }  // same host byte order on both ends
std::uint64_t get_u64(const char* p) {
  std::uint64_t v = 0;
  std::memcpy(&v, p, 8);
  return v;
}

// Ranks per machine, so that by default the processes of one machine share its cores.
int ranks_on_this_node(int rank) {
  MPI_Comm node;
  check_mpi(MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank, MPI_INFO_NULL, &node), "MPI_Comm_split_type");
  int local = 1;
  MPI_Comm_size(node, &local);
  MPI_Comm_free(&node);
  return local;
}

std::uint64_t sum_over_ranks(std::uint64_t value) {
  std::uint64_t total = 0;
  MPI_Request request;
  check_mpi(MPI_Iallreduce(&value, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD, &request), "MPI_Iallreduce");
  wait_politely(request);
  return total;
}

struct Shared {
  std::shared_ptr<const Scene> scene;
  BspTree bsp;
  survey::SurveyPlan plan;
  std::uint64_t broadcast_bytes = 0;
};

// ---- Rank 0: the queue, the journal, the files ----

survey::RunStats coordinate(const Renderer& renderer, const survey::ViewSet& views, survey::OpenedSurvey opened,
                            const SurveyArgs& args, int processes, int threads, std::uint64_t total_threads) {
  survey::RunStats run;
  run.processes = processes;
  run.threads = threads;
  run.views = views.size();
  run.recorded_before = opened.journal.records;
  run.torn_bytes = opened.journal.torn_bytes;
  survey::JournalWriter journal(std::filesystem::path(args.out) / survey::kJournalFile, opened.journal.valid_bytes);
  survey::WorkQueue queue(std::move(opened.pending), total_threads);
  std::mutex mutex;  // the journal and the counts, shared by the local workers and this thread
  std::uint64_t done = run.recorded_before;
  const auto start = StageClock::now();
  survey::WorkerPool pool(
      renderer, views, threads, [&] { return queue.take(1); },
      [&](const ViewRecord& record, std::string&& line) {
        const std::lock_guard lock(mutex);
        journal.append(line);
        ++done;
        ++run.run;
        run.failed_this_run += record.failed();
      });

  ProgressBar bar("surveying views");
  const Progress progress = bar.callback();
  auto last_report = StageClock::now();
  std::vector<char> buffer;
  int remote_done = 0;
  Backoff backoff;
  while (remote_done < processes - 1 || !pool.finished()) {
    int arrived = 0;
    MPI_Status status;
    check_mpi(MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (!arrived) {
      if (progress && elapsed_ms(last_report) > 100.0) {
        last_report = StageClock::now();
        const std::lock_guard lock(mutex);
        progress(done, run.views);
      }
      backoff.idle();
      continue;
    }
    backoff.busy();
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    buffer.resize(static_cast<std::size_t>(count));
    check_mpi(MPI_Recv(buffer.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
              "MPI_Recv");
    run.bytes_sent += static_cast<std::uint64_t>(count);
    if (status.MPI_TAG == kTagRequest) {
      const std::vector<std::uint64_t> chunk = queue.take(get_u64(buffer.data()));
      const int bytes = static_cast<int>(chunk.size() * 8);
      check_mpi(MPI_Send(chunk.data(), bytes, MPI_BYTE, status.MPI_SOURCE, kTagChunk, MPI_COMM_WORLD), "MPI_Send");
      run.bytes_sent += static_cast<std::uint64_t>(bytes);
    } else if (status.MPI_TAG == kTagRecords) {
      const std::uint64_t records = get_u64(buffer.data()), failed = get_u64(buffer.data() + 8);
      const std::lock_guard lock(mutex);
      journal.append(std::string_view(buffer.data() + 16, buffer.size() - 16));
      done += records;
      run.run += records;
      run.failed_this_run += failed;
    } else if (status.MPI_TAG == kTagDone) {
      ++remote_done;
    }
  }
  pool.join();
  run.views_ms = elapsed_ms(start);
  run.chunks = queue.chunks_handed_out();
  return run;
}

// ---- Ranks > 0: workers fed from rank 0 ----

void work_for_rank0(const Renderer& renderer, const survey::ViewSet& views, int threads) {
  std::mutex mutex;
  std::condition_variable more;
  std::deque<std::uint64_t> local;  // indices received, not yet started
  bool exhausted = false;
  std::string outgoing;  // finished records not yet sent
  std::uint64_t outgoing_records = 0, outgoing_failed = 0;

  survey::WorkerPool pool(
      renderer, views, threads,
      [&]() -> std::vector<std::uint64_t> {
        std::unique_lock lock(mutex);
        more.wait(lock, [&] { return !local.empty() || exhausted; });
        if (local.empty()) return {};
        const std::uint64_t index = local.front();
        local.pop_front();
        return {index};
      },
      [&](const ViewRecord& record, std::string&& line) {
        const std::lock_guard lock(mutex);
        outgoing += line;
        ++outgoing_records;
        outgoing_failed += record.failed();
      });

  bool requested = false;
  Backoff backoff;
  for (;;) {
    bool busy = false;
    std::string send;
    std::uint64_t records = 0, failed = 0;
    bool ask = false, finished = false;
    {
      const std::lock_guard lock(mutex);
      // Ask ahead, while the workers still have a view each, so they do not wait for the answer.
      ask = !exhausted && !requested && local.size() < static_cast<std::size_t>(threads);
      if (!outgoing.empty()) {
        send.swap(outgoing);
        records = std::exchange(outgoing_records, 0);
        failed = std::exchange(outgoing_failed, 0);
      }
      finished = exhausted && pool.finished() && outgoing.empty();
    }
    if (ask) {
      const std::uint64_t wanted = static_cast<std::uint64_t>(threads);
      check_mpi(MPI_Send(&wanted, 8, MPI_BYTE, 0, kTagRequest, MPI_COMM_WORLD), "MPI_Send");
      requested = busy = true;
    }
    if (!send.empty()) {
      std::string message;
      message.reserve(send.size() + 16);
      put_u64(message, records);
      put_u64(message, failed);
      message += send;
      check_mpi(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, 0, kTagRecords, MPI_COMM_WORLD), "MPI_Send");
      busy = true;
    }
    if (requested) {
      int arrived = 0;
      MPI_Status status;
      check_mpi(MPI_Iprobe(0, kTagChunk, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
      if (arrived) {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        std::vector<std::uint64_t> chunk(static_cast<std::size_t>(count) / 8);
        check_mpi(MPI_Recv(chunk.data(), count, MPI_BYTE, 0, kTagChunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
        {
          const std::lock_guard lock(mutex);
          if (chunk.empty()) exhausted = true;
          local.insert(local.end(), chunk.begin(), chunk.end());
        }
        more.notify_all();
        requested = false;
        busy = true;
      }
    }
    if (finished && send.empty()) break;
    if (busy)
      backoff.busy();
    else
      backoff.idle();
  }
  pool.join();
  const std::uint64_t none = 0;
  check_mpi(MPI_Send(&none, 8, MPI_BYTE, 0, kTagDone, MPI_COMM_WORLD), "MPI_Send");
}

// ---- Set-up: rank 0 prepares, everyone receives ----

// Rank 0: the inputs and the opened directory, or the error to report once every rank knows.
struct Setup {
  PreparedSurvey prepared;
  survey::OpenedSurvey opened;
  std::exception_ptr error;
};

Shared share_inputs(Setup& setup, int rank) {
  // The outcome first, so that every rank stops when rank 0 could not start.
  std::vector<std::uint8_t> failed = to_bytes(setup.error ? "1" : "0");
  broadcast_bytes(failed, rank);
  if (to_string(failed) != "0") return {};
  Shared shared;
  std::vector<std::uint8_t> scene_bytes, bsp_bytes, plan_bytes;
  if (rank == 0) {
    scene_bytes = scene_to_bytes(*setup.prepared.scene);
    if (!setup.prepared.bsp.empty()) bsp_bytes = setup.prepared.bsp.to_bytes();
    plan_bytes = to_bytes(survey::plan_to_json(setup.prepared.plan, true).dump());
  }
  broadcast_bytes(scene_bytes, rank);
  broadcast_bytes(bsp_bytes, rank);
  broadcast_bytes(plan_bytes, rank);
  shared.broadcast_bytes = scene_bytes.size() + bsp_bytes.size() + plan_bytes.size();
  if (rank == 0) {
    shared.scene = setup.prepared.scene;
    shared.bsp = setup.prepared.bsp;
    shared.plan = setup.prepared.plan;
  } else {
    auto scene = std::make_shared<const Scene>(scene_from_bytes(scene_bytes, "scene from rank 0"));
    if (!bsp_bytes.empty()) shared.bsp = BspTree::from_bytes(bsp_bytes, *scene, "BSP tree from rank 0");
    shared.plan = survey::plan_from_json(nlohmann::ordered_json::parse(to_string(plan_bytes)), "plan from rank 0");
    apply_environment(shared.plan.render);  // this machine's memory limit and kernels (not part of the plan)
    shared.scene = std::move(scene);
  }
  return shared;
}

int broadcast_status(int status, int rank) {
  std::vector<std::uint8_t> bytes = to_bytes(std::to_string(status));
  broadcast_bytes(bytes, rank);
  return std::stoi(to_string(bytes));
}

struct MpiSession {
  MpiSession() {
    int provided = 0;
    check_mpi(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    if (provided < MPI_THREAD_FUNNELED)
      throw Error(ErrorKind::InvalidArgument, "MPI", "the library cannot run beside threads (MPI_THREAD_FUNNELED)");
  }
  ~MpiSession() { MPI_Finalize(); }
};

// Anything thrown once the views run would leave the other ranks waiting: report it and end the
// job (the journal holds every record that reached rank 0).
[[noreturn]] void abort_job(int rank, const std::exception& e) {
  fmt::print(stderr, "sightline: error (rank {}): {}\n", rank, e.what());
  MPI_Abort(MPI_COMM_WORLD, 1);
  std::abort();
}

}  // namespace

int run_survey_mpi(const SurveyArgs& args) {
  MpiSession session;
  int rank = 0, processes = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &processes);
  // By default the ranks of one machine share its cores, and a rank never runs more threads than
  // the cores it may run on (mpirun binds each of up to two ranks to a core of its own).
  const int local_ranks = ranks_on_this_node(rank);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int threads = args.threads > 0 ? args.threads
                                       : std::max(1, std::min(tbb::info::default_concurrency(), cores / local_ranks));

  Setup setup;
  if (rank == 0) {
    try {
      setup.prepared = prepare_survey(args);
      setup.opened = survey::open_survey_dir(args.out, setup.prepared.plan);
    } catch (const std::exception&) {
      setup.error = std::current_exception();
    }
  }
  int status = 1;
  try {
    const Shared shared = share_inputs(setup, rank);
    if (!shared.scene) {
      if (rank == 0) std::rethrow_exception(setup.error);  // printed by the command, once
      // The other ranks end cleanly: mpirun kills every rank as soon as one exits non-zero, which
      // could be before rank 0 has printed the error. Rank 0's status is the job's.
      return 0;
    }
    Renderer renderer(shared.scene);
    if (!shared.bsp.empty()) renderer.set_bsp(shared.bsp);
    if (shared.plan.check) renderer.prepare(Method::RayCast);
    const survey::ViewSet views(shared.plan);
    const std::uint64_t total_threads = sum_over_ranks(static_cast<std::uint64_t>(threads));
    if (rank == 0) {
      survey::SurveyResult result;
      result.run = coordinate(renderer, views, std::move(setup.opened), args, processes, threads, total_threads);
      result.run.broadcast_bytes = shared.broadcast_bytes * static_cast<std::uint64_t>(processes - 1);
      const auto finishing = StageClock::now();
      result.summary = survey::finalize_survey(args.out, views, *shared.scene);
      result.run.finalize_ms = elapsed_ms(finishing);
      status = finish_survey(args, setup.prepared, result);
    } else {
      work_for_rank0(renderer, views, threads);
    }
  } catch (const std::exception& e) {
    if (setup.error) throw;  // rank 0's set-up error, already known to every rank
    abort_job(rank, e);
  }
  return broadcast_status(status, rank);
}

}  // namespace sightline::app
