#pragma once
// The files a run reads, opened here, and no output over them: `replay same.fnrec --export-csv
// same.fnrec` once replaced the recording with its own export, `record --device replay:r.fnrec
// --out r.fnrec` truncated it. Readers open through openInput / fileText, which note the file;
// every output (io/files/atomic_file, recordings) asks first. Programs turn the guard on; a
// library user may too.
#include <fstream>
#include <string>

namespace flexnav {

void guardInputs(bool on);

/// Remembers `path` as this run's input (when the guard is on).
void noteInput(const std::string& path);

/// Opens an input and notes it; throws std::runtime_error "PATH: cannot open WHAT".
std::ifstream openInput(const std::string& path, const std::string& what = "file",
                        std::ios::openmode mode = std::ios::in);

/// A whole input file as text, noted; throws std::runtime_error "PATH: cannot open WHAT" or
/// "PATH: cannot read WHAT".
std::string fileText(const std::string& path, const std::string& what = "file");

/// Throws std::runtime_error "OUT: is also this run's input; write the output elsewhere" when
/// `path` is a file noted as an input (the same file by any name: links, ./, ..).
void refuseOutputOverInput(const std::string& path);

}  // namespace flexnav
