#pragma once
// One run's hold on its output folder, and what it says when it is interrupted.
//
// One writer per folder: claim_output_dir takes an advisory lock (flock) on the folder itself, which the
// kernel releases when the process ends, however it ends. The holder's host, process id and command line
// sit in DIR/.hopf.lock for as long as it runs; a second run finds the lock taken and refuses with them
// (an InputError, before it touches anything). A .hopf.lock whose process died without removing it (kill
// -9, a node lost) is taken over, with a line that says so.
//
// SIGINT and SIGTERM: every result file of hopf is written to a new file and renamed over the old one
// (io/output.hpp, the checkpoints), so the files are complete and consistent at every moment, and the run
// can stop at once, which it must under mpirun (it forwards the signal to the ranks and kills them a
// second later). The handler writes one prepared line on rank 0 (set_interrupt_note: what the folder keeps
// and the command that goes on), removes .hopf.lock and ends the process with 128 + the signal (130, 143).
#include <string>

namespace hopf {

// The command line as a shell would take it back (arguments quoted where needed).
std::string shell_command(int argc, char** argv);

// Locks dir (created if needed) for this process; throws InputError naming the folder and the holder when
// another live run holds it. Called by prepare_output_dir (io/output.hpp) before its checks; the holder's
// line is written only once the run goes on (hold_output_dir).
void claim_output_dir(const std::string& dir);
// After the run's input checks: writes dir/.hopf.lock (host, process id, command), saying so when it
// takes over a stale one; removed at exit and by the interrupt handler.
void hold_output_dir(const std::string& command_line);

// SIGINT / SIGTERM handlers for this process (every rank); `speaks`: this rank writes the note.
void install_interrupt_handlers(bool speaks);
// The line the handler writes after "hopf: interrupted by SIGTERM; " (what is kept, how to go on).
// Safe to call as often as results are written: the handler reads only a finished copy.
void set_interrupt_note(const std::string& note);

}  // namespace hopf
