#include "synopset/net/metrics.hpp"

#include <set>
#include <sstream>

#include "synopset/net/dataset_registry.hpp"

namespace synopset::net {
namespace {

void metric(std::ostringstream& out, const char* name, const char* type, const char* help, double value) {
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " " << type << "\n"
      << name << " " << value << "\n";
}

/// One gauge family with a sample per dataset, labelled by its id.
template <typename Value>
void per_dataset(std::ostringstream& out, const DatasetRegistry& datasets, const char* name, const char* help,
                 Value value) {
  out << "# HELP " << name << " " << help << "\n# TYPE " << name << " gauge\n";
  for (const auto& d : datasets.all()) out << name << "{dataset=\"" << d->id() << "\"} " << value(*d) << "\n";
}

}  // namespace

std::string Metrics::prometheus_text(const DatasetRegistry& datasets) const {
  std::ostringstream out;
  metric(out, "synopset_sessions_active", "gauge", "WebSocket sessions open", double(sessions_active.load()));
  metric(out, "synopset_sessions_total", "counter", "WebSocket sessions opened",
         double(sessions_total.load()));
  metric(out, "synopset_http_requests_total", "counter", "HTTP requests answered",
         double(http_requests_total.load()));
  metric(out, "synopset_ws_messages_received_total", "counter", "WebSocket messages received",
         double(ws_messages_received_total.load()));
  metric(out, "synopset_ws_errors_sent_total", "counter", "error messages sent",
         double(ws_errors_sent_total.load()));
  metric(out, "synopset_ws_messages_coalesced_total", "counter", "queued state/progress messages replaced",
         double(ws_messages_coalesced_total.load()));
  metric(out, "synopset_connections_refused_total", "counter", "connections closed: max-connections reached",
         double(connections_refused_total.load()));
  metric(out, "synopset_images_refused_total", "counter", "images and screenshots refused: render queue full",
         double(images_refused_total.load()));
  metric(out, "synopset_frames_rendered_total", "counter", "frames rendered",
         double(frames_rendered_total.load()));
  metric(out, "synopset_frames_sent_total", "counter", "frames sent to clients",
         double(frames_sent_total.load()));
  metric(out, "synopset_frames_skipped_total", "counter", "frames not sent: two unacknowledged",
         double(frames_skipped_total.load()));
  metric(out, "synopset_bytes_sent_total", "counter", "WebSocket bytes sent",
         double(bytes_sent_total.load()));
  metric(out, "synopset_render_ms_total", "counter", "milliseconds spent rendering (scene, GL, read-back)",
         double(render_us_total.load()) / 1000.0);
  metric(out, "synopset_encode_ms_total", "counter", "milliseconds spent encoding JPEG/PNG",
         double(encode_us_total.load()) / 1000.0);
  metric(out, "synopset_render_errors_total", "counter", "failed renders",
         double(render_errors_total.load()));
  std::set<const parallel::ThreadBudget*> budgets;  // the datasets' (`serve` gives them all one)
  for (const auto& d : datasets.all())
    if (d->options().budget) budgets.insert(d->options().budget.get());
  double limit = 0, busy = 0, peak = 0;
  for (const auto* b : budgets) {
    limit += b->threads();
    busy += b->busy();
    peak += b->peak();
  }
  metric(out, "synopset_background_workers", "gauge",
         "--threads: background tasks (loading, indexing, "
         "SynopBond) that may run at once",
         limit);
  metric(out, "synopset_background_workers_busy", "gauge", "background tasks running now", busy);
  metric(out, "synopset_background_workers_peak", "gauge", "most background tasks that ran at once", peak);
  per_dataset(out, datasets, "synopset_dataset_frames", "complete frames indexed",
              [](const Dataset& d) { return double(d.frame_count()); });
  per_dataset(out, datasets, "synopset_dataset_index_fraction", "fraction of the trajectory indexed",
              [](const Dataset& d) { return d.progress().index_fraction; });
  per_dataset(out, datasets, "synopset_dataset_bonds_fraction", "fraction of frames in the SynopBond table",
              [](const Dataset& d) { return d.progress().bonds.fraction; });
  return out.str();
}

}  // namespace synopset::net
