#include "io/igtl/igtl_client_latency.h"

#include <algorithm>

#include "core/common/percentile.h"

namespace flexnav {

namespace {

template <typename Part>
std::vector<double> partOf(const std::vector<IgtlStateTiming>& states, std::size_t from, Part part) {
  std::vector<double> values;
  values.reserve(states.size() - std::min(from, states.size()));
  for (std::size_t i = from; i < states.size(); ++i) values.push_back(part(states[i]));
  return values;
}

template <typename Part>
LatencySpread spreadOver(const std::vector<IgtlClientTimings>& clients, Part part) {
  std::vector<double> values;
  for (const IgtlClientTimings& c : clients)
    for (const IgtlStateTiming& s : c.states) values.push_back(part(s));
  return spreadOf(values);
}

}  // namespace

LatencySpread spreadOf(const std::vector<double>& values_us) {
  if (values_us.empty()) return {};
  return {percentile(values_us, 0.5), percentile(values_us, 0.99), *std::max_element(values_us.begin(), values_us.end())};
}

IgtlClientLatency latencyOf(const IgtlClientTimings& timings, std::size_t from) {
  IgtlClientLatency l;
  l.client = timings.client;
  l.peer = timings.peer;
  l.states = timings.states.size() - std::min(from, timings.states.size());
  l.pipeline = spreadOf(partOf(timings.states, from, [](const IgtlStateTiming& s) { return s.pipeline_us; }));
  l.wait = spreadOf(partOf(timings.states, from, [](const IgtlStateTiming& s) { return s.wait_us; }));
  l.send = spreadOf(partOf(timings.states, from, [](const IgtlStateTiming& s) { return s.send_us; }));
  l.total = spreadOf(partOf(timings.states, from, [](const IgtlStateTiming& s) { return s.total_us(); }));
  return l;
}

void IgtlClientLatencies::add(std::vector<IgtlClientTimings> taken) {
  for (IgtlClientTimings& t : taken) {
    auto same = std::find_if(clients_.begin(), clients_.end(), [&](const IgtlClientTimings& c) { return c.client == t.client; });
    if (same == clients_.end()) {
      clients_.push_back(std::move(t));
      told_.push_back(0);
      continue;
    }
    same->states.insert(same->states.end(), t.states.begin(), t.states.end());
  }
}

std::vector<IgtlClientLatency> IgtlClientLatencies::overall() const {
  std::vector<IgtlClientLatency> all;
  for (const IgtlClientTimings& c : clients_) all.push_back(latencyOf(c));
  return all;
}

std::vector<IgtlClientLatency> IgtlClientLatencies::sinceLastCall() {
  std::vector<IgtlClientLatency> recent;
  for (std::size_t i = 0; i < clients_.size(); ++i) {
    if (told_[i] < clients_[i].states.size()) recent.push_back(latencyOf(clients_[i], told_[i]));
    told_[i] = clients_[i].states.size();
  }
  return recent;
}

LatencySpread IgtlClientLatencies::pipeline() const {
  return spreadOver(clients_, [](const IgtlStateTiming& s) { return s.pipeline_us; });
}

LatencySpread IgtlClientLatencies::total() const {
  return spreadOver(clients_, [](const IgtlStateTiming& s) { return s.total_us(); });
}

}  // namespace flexnav
