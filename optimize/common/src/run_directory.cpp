// run.json and the create-or-resume rule of a run directory.
#include "hydroride/optimize/common/run_directory.hpp"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hydroride/input_error.hpp"
#include "hydroride/kernel_path.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/version.hpp"

namespace hydroride::optimize::detail {

namespace {

std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

void write_run_json(const std::filesystem::path& file, const std::string& fingerprint, const std::string& study) {
  nlohmann::ordered_json run = {{"study", study}, {"fingerprint", fingerprint}, {"kernel_path", kernel_path()}};
  studies::write_stamped_json(file, run);
}

void check_run_json(const std::filesystem::path& file, const std::string& fingerprint) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": missing, so the run in this directory cannot be resumed");
  nlohmann::json run;
  try {
    in >> run;
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string() + ": not valid JSON, so the run cannot be resumed");
  }
  if (run.value("fingerprint", std::string()) != fingerprint)
    throw InputError(file.string() + ": the run in this directory was made from another study (or other --set "
                     "values): resume with the same study, or start a new run in another --out");
}

}  // namespace

std::string document_fingerprint(const std::string& command, const studies::StudyDocument& document) {
  std::ostringstream text;
  text << "hydroride " << command << " 1\n" << document.root();
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fnv1a(text.str())));
  return hex;
}

std::vector<LoggedEvaluation> open_run_directory(const std::filesystem::path& dir, EvaluationLog& log,
                                                 const std::string& fingerprint, const std::string& study_name,
                                                 bool resume) {
  std::filesystem::create_directories(dir);
  if (resume) {
    check_run_json(dir / "run.json", fingerprint);
    return log.resume();
  }
  if (std::filesystem::exists(log.file()))
    throw InputError(log.file().string() + ": exists: pass --resume to continue that run, or remove it (or choose "
                     "another --out) to start a new one");
  write_run_json(dir / "run.json", fingerprint, study_name);
  log.create();
  return {};
}

}  // namespace hydroride::optimize::detail
