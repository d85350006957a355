#include "io/igtl/igtl_client_latency.h"

#include <algorithm>

#include "core/common/percentile.h"

namespace flexnav {

namespace {

std::vector<double> from(const std::vector<float>& values, std::size_t first) {
  return {values.begin() + static_cast<std::ptrdiff_t>(std::min(first, values.size())), values.end()};
}

std::vector<double> sumOf(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  std::vector<double> sum(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) sum[i] = a[i] + b[i] + c[i];
  return sum;
}

}  // namespace

LatencySpread spreadOf(const std::vector<double>& values_us) {
  if (values_us.empty()) return {};
  return {percentile(values_us, 0.5), percentile(values_us, 0.99), *std::max_element(values_us.begin(), values_us.end())};
}

void IgtlClientLatencies::add(const std::vector<IgtlClientTimings>& taken) {
  for (const IgtlClientTimings& t : taken) {
    auto same = std::find_if(clients_.begin(), clients_.end(), [&](const Client& c) { return c.client == t.client; });
    if (same == clients_.end()) same = clients_.insert(clients_.end(), Client{t.client, t.peer, {}, {}, {}, 0});
    for (const IgtlStateTiming& s : t.states) {
      same->pipeline_us.push_back(static_cast<float>(s.pipeline_us));
      same->wait_us.push_back(static_cast<float>(s.wait_us));
      same->send_us.push_back(static_cast<float>(s.send_us));
    }
  }
}

IgtlClientLatency IgtlClientLatencies::latencyOf(const Client& c, std::size_t first) {
  IgtlClientLatency l;
  l.client = c.client;
  l.peer = c.peer;
  const std::vector<double> pipeline = from(c.pipeline_us, first), wait = from(c.wait_us, first), send = from(c.send_us, first);
  l.states = pipeline.size();
  l.pipeline = spreadOf(pipeline);
  l.wait = spreadOf(wait);
  l.send = spreadOf(send);
  l.total = spreadOf(sumOf(pipeline, wait, send));
  return l;
}

std::vector<IgtlClientLatency> IgtlClientLatencies::overall() const {
  std::vector<IgtlClientLatency> all;
  for (const Client& c : clients_) all.push_back(latencyOf(c, 0));
  return all;
}

std::vector<IgtlClientLatency> IgtlClientLatencies::sinceLastCall() {
  std::vector<IgtlClientLatency> recent;
  for (Client& c : clients_) {
    if (c.told < c.pipeline_us.size()) recent.push_back(latencyOf(c, c.told));
    c.told = c.pipeline_us.size();
  }
  return recent;
}

LatencySpread IgtlClientLatencies::pipeline() const {
  std::vector<double> all;
  for (const Client& c : clients_) all.insert(all.end(), c.pipeline_us.begin(), c.pipeline_us.end());
  return spreadOf(all);
}

LatencySpread IgtlClientLatencies::total() const {
  std::vector<double> all;
  for (const Client& c : clients_) {
    const std::vector<double> sum = sumOf(from(c.pipeline_us, 0), from(c.wait_us, 0), from(c.send_us, 0));
    all.insert(all.end(), sum.begin(), sum.end());
  }
  return spreadOf(all);
}

}  // namespace flexnav
