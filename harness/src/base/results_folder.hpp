// A run's results folder, complete or absent: the run writes into a
// temporary folder beside the destination (.NAME.tmp-XXXXXX) and commit()
// renames it into place. A run that fails or is interrupted leaves nothing:
// the destructor removes the temporary folder.
//
// The destination is checked before any work: a folder that does not exist
// or is empty is taken; a previous results folder (its run.json or tune.json says "tool":
// "clusterlab") is replaced whole at commit (renamed aside, the new one
// renamed in, the old one deleted); any other folder or a file is refused.
// Without --out the folder is results/runs/SCENE-TIME, or SCENE-TIME-2, -3,
// ... when that exists: commit claims the name with an atomic
// rename-without-replace, so two runs in the same second never share one.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace clusterlab {

class ResultsFolder
{
public:
  // `out` empty: the default under results/runs. Throws std::runtime_error.
  ResultsFolder(const std::string& out, const std::string& sceneName);
  ~ResultsFolder();
  ResultsFolder(const ResultsFolder&)            = delete;
  ResultsFolder& operator=(const ResultsFolder&) = delete;

  // Where the run writes until commit.
  const std::filesystem::path& temporary() const { return m_temporary; }
  // `path` moved into the temporary folder when it lies inside the
  // destination (--export-clusters OUT/clu), so it lands with the rest.
  std::string inside(const std::string& path) const;
  // Moves the folder into place and returns its final path.
  std::filesystem::path commit();
  // One warning per temporary folder of another run or tune found beside
  // this one (".NAME.tmp-XXXXXX", ".NAME.old-XXXXXX"): left by one that was
  // killed, or in use by one running now, which is why they are reported,
  // not removed.
  const std::vector<std::string>& strayTemporaries() const { return m_strays; }

private:
  std::filesystem::path commitDefault();
  std::filesystem::path commitReplacing();

  std::filesystem::path    m_destination, m_temporary;
  bool                     m_default = false, m_committed = false;
  std::vector<std::string> m_strays;
};

// Whether `folder` holds a run.json or tune.json written by clusterlab.
bool isResultsFolder(const std::filesystem::path& folder);

// A folder of `path`'s name made beside it: ".NAME.WHAT-XXXXXX" (mkdtemp).
std::filesystem::path makeSiblingFolder(const std::filesystem::path& path, const std::string& what);

}  // namespace clusterlab
