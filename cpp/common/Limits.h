#pragma once
// The size limits of every input, declared once. The C++ core enforces them
// before any work starts (so both command lines and Python refuse the same
// inputs with the same message), and the Python side reads the same values
// from `missionplan._core.limits` for the checks it makes itself (map
// images, generated problems, JSON nesting). docs/limits.md lists them; a
// test checks the table against these values.
//
// Each is far above any real problem and low enough that the memory an
// input can make the planner use stays bounded (benchmarks/memory.py prints
// the figures).

#include <cstddef>
#include <cstdint>

namespace missionplan::limits {

/// Bytes of mission text.
inline constexpr std::size_t kMaxMissionBytes = 1u << 20;
/// Parentheses and atleast(...) nested inside one another.
inline constexpr int kMaxMissionNesting = 1000;
/// Tasks of one mission.
inline constexpr std::size_t kMaxTasks = 10000;
/// Sites of one problem or scenario (the cost matrix holds sites^2 numbers).
inline constexpr std::size_t kMaxSites = 5000;
/// Population of the genetic algorithm.
inline constexpr int kMaxPopulation = 100000;
/// Genome length of the genetic algorithm.
inline constexpr int kMaxGenomeLength = 100000;
/// Population x genome length (the GA keeps a few buffers of this many sites).
inline constexpr std::int64_t kMaxGenomeCells = 20'000'000;
/// Generations of the genetic algorithm (a count, not a size: the int range).
inline constexpr int kMaxGenerations = 2'000'000'000;
/// Sampled roadmap milestones, and milestones the expansion may add.
inline constexpr int kMaxMilestones = 200000;
/// Neighbours each roadmap milestone tries to connect to.
inline constexpr int kMaxNeighbors = 1000;
/// Pixels of a map image (width x height), checked from the header before decoding.
inline constexpr std::int64_t kMaxMapPixels = 64'000'000;
/// Obstacle blocks of a map after merging its occupied cells into
/// rectangles (about 700 bytes each in FCL; an office map has a few hundred).
inline constexpr std::size_t kMaxObstacleShapes = 1'000'000;
/// Nesting of arrays and objects in a JSON file (a problem needs 3).
inline constexpr int kMaxJsonDepth = 64;
/// Entries of a GA result's convergence history: one per generation up to
/// this, then every 2nd, 4th, ... generation and every improvement.
inline constexpr std::size_t kMaxHistory = 10000;
/// Random seeds are integers 0 .. 2^64 - 1.
inline constexpr std::uint64_t kMaxSeed = UINT64_MAX;

}  // namespace missionplan::limits
