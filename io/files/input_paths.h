#pragma once
// No output replaces a file the same run reads: `replay same.fnrec --export-csv same.fnrec` once
// replaced the recording with its own export, `record --device replay:r.fnrec --out r.fnrec`
// truncated it. Readers note what they open; every output (io/files/atomic_file, recordings)
// asks first. Programs turn the guard on; a library user may too.
#include <string>

namespace flexnav {

void guardInputs(bool on);

/// Remembers `path` as this run's input (when the guard is on).
void noteInput(const std::string& path);

/// Throws std::runtime_error "OUT: is also this run's input; write the output elsewhere" when
/// `path` is a file noted as an input (the same file by any name: links, ./, ..).
void refuseOutputOverInput(const std::string& path);

}  // namespace flexnav
