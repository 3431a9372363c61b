#include "solve/LocalSearch.h"

#include <algorithm>
#include <cmath>

namespace missionplan {

LocalSearch::LocalSearch(const Mission& mission, const CostMatrix& costs,
                         std::shared_ptr<const CandidateLists> candidates)
    : mission_(&mission), costs_(&costs), prefix_(mission, costs) {
    for (const Task& task : mission.tasks()) {
        std::vector<int> alt;
        for (int s : task.atoms())
            if (!mission.isAvoided(s)) alt.push_back(s);
        alternatives_.push_back(std::move(alt));
    }
    const int n = costs.numSites();
    inSegment_.assign(static_cast<std::size_t>(mission.numTasks()) * static_cast<std::size_t>(n), 0);
    // The triangle inequality, checked on a sample of triples (all of them
    // for small matrices): insert moves only pay off where it fails.
    // The sampled columns are copied first so that the inner loop reads
    // contiguous memory (column by column it missed the cache on every row:
    // 0.1 s at 2,000 sites); the triples and the test are the same.
    if (n >= kLargeSites) {
        // Large missions: the candidate lists first, and the triangle
        // inequality checked on the triples a -> s -> b with s a candidate of
        // a and b one of s (O(n k^2)), the only shortcuts the insert move
        // looks for there (vias()).
        std::vector<std::uint8_t> avoided(static_cast<std::size_t>(n), 0);
        for (int q = 0; q < n; ++q) avoided[static_cast<std::size_t>(q)] = mission.isAvoided(q) ? 1 : 0;
        cand_ = candidates ? std::move(candidates) : std::make_shared<CandidateLists>(costs, kCandidates, avoided);
        findGroups();
        queue_.assign(static_cast<std::size_t>(n), 0);
        queued_.assign(static_cast<std::size_t>(n), 0);
        for (int a = -1; a < n && metric_; ++a)
            for (int x = 0; x < cand_->count(a) && metric_; ++x) {
                const int v = cand_->of(a)[x];
                for (int y = 0; y < cand_->count(v); ++y) {
                    const int b = cand_->of(v)[y];
                    if (b == a) continue;
                    const double direct = leg(a, b);
                    if (leg(a, v) + costs.at(v, b) < direct - 1e-9 * (1.0 + direct)) {
                        metric_ = false;
                        break;
                    }
                }
            }
        return;
    }
    const int step = std::max(1, n / 60);
    std::vector<int> bs;
    for (int b = 0; b < n; b += step) bs.push_back(b);
    std::vector<double> column(bs.size() * static_cast<std::size_t>(n));
    for (int s = 0; s < n; ++s)
        for (std::size_t k = 0; k < bs.size(); ++k)
            column[k * static_cast<std::size_t>(n) + static_cast<std::size_t>(s)] = costs.at(s, bs[k]);
    for (int a = -1; a < n && metric_; a += (a < 0 ? 1 : step))
        for (std::size_t k = 0; k < bs.size() && metric_; ++k) {
            const int b = bs[k];
            const double* toB = column.data() + k * static_cast<std::size_t>(n);
            const double limit = leg(a, b) - 1e-9 * (1.0 + leg(a, b));
            for (int s = 0; s < n; ++s)
                if (s != b && s != a && leg(a, s) + toB[s] < limit) {
                    metric_ = false;
                    break;
                }
        }
    if (!metric_) via_.assign(static_cast<std::size_t>(n + 1) * static_cast<std::size_t>(n) * kVias, -2);
}

const int* LocalSearch::vias(int from, int to) {
    // Up to kVias sites through which from -> to is cheaper than directly,
    // best first; -1 ends the list. Large missions: among the candidates of
    // both ends only, computed each time (a table would take (n + 1) x n x
    // kVias ints: 91 MB at 2,392 sites).
    const int n = costs_->numSites();
    int* v = viaScratch_;
    if (!cand_) {
        v = via_.data() +
            (static_cast<std::size_t>(from + 1) * static_cast<std::size_t>(n) + static_cast<std::size_t>(to)) * kVias;
        if (v[0] != -2) return v;
    }
    std::fill(v, v + kVias, -1);
    double gain[kVias];
    const double direct = leg(from, to) - tolerance_;
    const int fromCount = cand_ ? cand_->count(from) : 0;
    const int total = cand_ ? fromCount + cand_->count(to) : n;
    for (int w = 0; w < total; ++w) {
        const int s = !cand_ ? w : (w < fromCount ? cand_->of(from)[w] : cand_->of(to)[w - fromCount]);
        if (s == to || s == from || mission_->isAvoided(s)) continue;
        const double d = leg(from, s) + costs_->at(s, to);
        if (!(d < direct)) continue;
        if (cand_ && std::find(v, v + kVias, s) != v + kVias) continue;  // in both lists
        // Insertion into the sorted list.
        int q = kVias;
        while (q > 0 && (v[q - 1] < 0 || d < gain[q - 1])) --q;
        if (q >= kVias) continue;
        for (int z = kVias - 1; z > q; --z) {
            v[z] = v[z - 1];
            gain[z] = gain[z - 1];
        }
        v[q] = s;
        gain[q] = d;
    }
    return v;
}

void LocalSearch::findGroups() {
    // A task is a conjunction of groups when its circuit is one atom, one OR
    // of atoms, or an AND whose inputs are atoms and ORs of atoms, every
    // atom feeding one gate once. It holds on a segment exactly when every
    // group has a visit there.
    const Mission& m = *mission_;
    for (int t = 0; t < m.numTasks(); ++t) {
        const Task& task = m.task(t);
        const std::vector<Gate>& gates = task.gates();
        const int root = task.rootGate();
        bool ok = !task.trueOnEmpty();
        std::vector<int> inputs(gates.size(), 0);
        for (std::size_t g = 0; g < gates.size(); ++g)
            if (gates[g].parent >= 0) ++inputs[static_cast<std::size_t>(gates[g].parent)];
        for (int a = 0; a < task.numAtoms() && ok && root >= 0; ++a) {
            if (task.atomGatesEnd(a) - task.atomGatesBegin(a) != 1)
                ok = false;
            else
                ++inputs[static_cast<std::size_t>(*task.atomGatesBegin(a))];
        }
        for (std::size_t g = 0; g < gates.size() && ok; ++g) {
            const Gate& gate = gates[g];
            if (gate.negate)
                ok = false;
            else if (static_cast<int>(g) == root)
                ok = gate.threshold == 1 || gate.threshold == inputs[g];  // an OR, or an AND
            else
                ok = gate.parent == root && gate.threshold == 1 && gates[static_cast<std::size_t>(root)].threshold > 1;
        }
        if (root >= 0 && ok && gates[static_cast<std::size_t>(root)].threshold == 1)
            for (std::size_t g = 0; g < gates.size(); ++g) ok = ok && static_cast<int>(g) == root;
        std::vector<int> of;
        if (ok) {
            const int base = static_cast<int>(groupMembers_.size());
            std::vector<int> idOfGate(gates.size(), -1);
            const bool rootIsOr = root >= 0 && gates[static_cast<std::size_t>(root)].threshold == 1;
            for (int a = 0; a < task.numAtoms(); ++a) {
                int id;
                const int g = root < 0 ? -1 : *task.atomGatesBegin(a);
                if (root < 0 || (g == root && !rootIsOr)) {
                    id = static_cast<int>(groupMembers_.size());  // an atom of the AND: its own group
                    groupMembers_.emplace_back();
                } else {
                    int& gid = idOfGate[static_cast<std::size_t>(g)];
                    if (gid < 0) {
                        gid = static_cast<int>(groupMembers_.size());
                        groupMembers_.emplace_back();
                    }
                    id = gid;
                }
                of.push_back(id);
                const int site = task.atoms()[static_cast<std::size_t>(a)];
                if (!m.isAvoided(site)) groupMembers_[static_cast<std::size_t>(id)].push_back(site);
            }
            groupBase_.push_back(base);
        } else {
            groupBase_.push_back(-1);
        }
        groupOf_.push_back(std::move(of));
    }
    groupVisits_.assign(groupMembers_.size(), 0);
}

bool LocalSearch::keepsCompletions(std::size_t first, std::size_t last) const {
    // Positions [first, last] lie in the segment of a task that is a
    // conjunction of sites, and are reordered among themselves: the segment
    // sees the same sites, so the task holds at its end; it holds no sooner
    // when the new last visit of the segment is the only visit to a site the
    // task names. Every other segment is as it was.
    const std::vector<int>& p = *plan_;
    if (buf_.size() != p.size() || last >= p.size()) return false;
    const int t = owner_[first];
    if (owner_[last] != t || groupBase_[static_cast<std::size_t>(t)] < 0) return false;
    const long end = prefix_.completion(t);
    if (end < 0 || static_cast<long>(last) >= end) return false;
    for (std::size_t q = first; q <= last; ++q)
        if (count_[static_cast<std::size_t>(buf_[q])] != 1) return false;
    if (static_cast<long>(last) == end - 1) {
        const int g = groupOfSite(t, buf_[last]);
        if (g < 0 || groupVisits_[static_cast<std::size_t>(g)] != 1) return false;
    }
    return true;
}

bool LocalSearch::acceptPermutation(std::size_t first, std::size_t last) {
    ++evaluations_;
    const int pending = pending_;
    pending_ = 0;
    const double cost = prefix_.permutedCost(buf_.data(), first, last);
    if (!(cost < cost_ - tolerance_)) return false;
    prefix_.adoptPermutation(buf_.data(), first, last);
    plan_->swap(buf_);
    const std::vector<int>& p = *plan_;
    // Each site of the range is visited once: its chain is its position.
    for (std::size_t q = first; q <= last; ++q) posHead_[static_cast<std::size_t>(p[q])] = static_cast<int>(q);
    const std::size_t end = std::min(last + 1, p.size() - 1);
    const double f0 = fwd_[end], r0 = rev_[end];
    for (std::size_t q = std::max<std::size_t>(first, 1); q <= end; ++q) {
        fwd_[q] = fwd_[q - 1] + leg(p[q - 1], p[q]);
        rev_[q] = rev_[q - 1] + leg(p[q], p[q - 1]);
    }
    const double df = fwd_[end] - f0, dr = rev_[end] - r0;
    for (std::size_t q = end + 1; q < p.size(); ++q) {
        fwd_[q] += df;
        rev_[q] += dr;
    }
    cost_ = std::min(cost_, cost);
    for (int q = 0; q < pending; ++q) push(pend_[q]);
    return true;
}

bool LocalSearch::accept(std::size_t first, long last, bool freeMove, bool permutation) {
    if (permutation && cand_ && last >= static_cast<long>(first) &&
        keepsCompletions(first, static_cast<std::size_t>(last)))
        return acceptPermutation(first, static_cast<std::size_t>(last));
    ++evaluations_;
    const int pending = pending_;
    pending_ = 0;
    double cost = 0.0;
    std::size_t length = 0;
    if (!prefix_.verify(buf_.data(), buf_.size(), first, last, cost, length)) return false;
    if (freeMove ? cost > cost_ + tolerance_ : !(cost < cost_ - tolerance_)) return false;
    buf_.resize(length);
    plan_->swap(buf_);
    cost_ = std::min(cost_, cost);
    markSegments();
    // The ends of the changed edges are looked at again (large missions).
    if (cand_)
        for (int q = 0; q < pending; ++q) push(pend_[q]);
    return true;
}

void LocalSearch::push(int site) {
    const std::size_t s = static_cast<std::size_t>(site);
    if (queued_[s]) return;
    queued_[s] = 1;
    queue_[(queueHead_ + queueSize_++) % queue_.size()] = site;
}

void LocalSearch::markSegments() {
    // Owner task and segment stamp of every position (stamps index segments,
    // so "site s is in the segment of position i" is one comparison).
    const Mission& m = *mission_;
    const std::vector<int>& plan = *plan_;
    prefix_.reset(plan);
    const std::size_t n = static_cast<std::size_t>(costs_->numSites());
    for (std::size_t q : marked_) inSegment_[q] = 0;
    marked_.clear();
    owner_.assign(plan.size(), m.numTasks() - 1);
    std::size_t p = 0;
    for (int t = 0; t < m.numTasks(); ++t) {
        const long end = prefix_.completion(t);
        const std::size_t e = end < 0 ? plan.size() : static_cast<std::size_t>(end);
        for (; p < e && p < plan.size(); ++p) {
            owner_[p] = t;
            const std::size_t q = static_cast<std::size_t>(t) * n + static_cast<std::size_t>(plan[p]);
            if (!inSegment_[q]) marked_.push_back(q);
            inSegment_[q] = 1;
        }
    }
    if (!cand_) return;
    std::fill(groupVisits_.begin(), groupVisits_.end(), 0);
    for (std::size_t q = 0; q < plan.size(); ++q) {
        const int g = groupBase_[static_cast<std::size_t>(owner_[q])] < 0 ? -1 : groupOfSite(owner_[q], plan[q]);
        if (g >= 0) ++groupVisits_[static_cast<std::size_t>(g)];
    }
    posHead_.assign(n, -1);
    posNext_.assign(plan.size(), -1);
    count_.assign(n, 0);
    for (std::size_t q = plan.size(); q-- > 0;) {
        ++count_[static_cast<std::size_t>(plan[q])];
        int& head = posHead_[static_cast<std::size_t>(plan[q])];
        posNext_[q] = head;
        head = static_cast<int>(q);
    }
    fwd_.assign(plan.size(), 0.0);
    rev_.assign(plan.size(), 0.0);
    for (std::size_t q = 1; q < plan.size(); ++q) {
        fwd_[q] = fwd_[q - 1] + leg(plan[q - 1], plan[q]);
        rev_[q] = rev_[q - 1] + leg(plan[q], plan[q - 1]);
    }
}

bool LocalSearch::improve(std::vector<int>& plan, double& cost, Deadline* deadline, const std::vector<int>& reference) {
    if (!cand_) return improve(plan, cost, deadline);
    plan_ = &plan;
    cost_ = cost;
    tolerance_ = 1e-10 * (1.0 + std::abs(cost));
    markSegments();
    const bool changed = improveQueued(&reference, deadline);
    cost = cost_;
    plan_ = nullptr;
    return changed;
}

bool LocalSearch::improve(std::vector<int>& plan, double& cost, Deadline* deadline) {
    plan_ = &plan;
    cost_ = cost;
    tolerance_ = 1e-10 * (1.0 + std::abs(cost));
    markSegments();
    if (cand_) {
        const bool changed = improveQueued(nullptr, deadline);
        cost = cost_;
        plan_ = nullptr;
        return changed;
    }
    bool changed = false;
    // The moves at one position cost O(plan length) deltas; so does a kept move.
    const auto work = [&] { return static_cast<std::uint64_t>(plan_->size()) + 1; };
    bool stopped = false;
    for (bool improved = true; improved && !stopped;) {
        improved = false;
        for (std::size_t i = 0; i < plan_->size() && !(stopped = tick(deadline, work())); ++i) {
            while (i < plan_->size() && (deleteAt(i) || replaceAt(i) || orOptAt(i) || twoOptAt(i) || swapAt(i) ||
                                         (!metric_ && insertAt(i)))) {
                improved = true;
                if ((stopped = tick(deadline, work()))) break;
            }
        }
        changed = changed || improved;
    }
    cost = cost_;
    plan_ = nullptr;
    return changed;
}

bool LocalSearch::deleteAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    if (i + 1 >= p.size()) return false;  // the last visit finishes the mission
    const int prev = i == 0 ? -1 : p[i - 1];
    const double delta = leg(prev, p[i + 1]) - leg(prev, p[i]) - leg(p[i], p[i + 1]);
    if (!better(delta) && delta > tolerance_) return false;
    // A free delete (delta 0, a repeated site) is taken too when it stays valid.
    buf_.assign(p.begin(), p.end());
    buf_.erase(buf_.begin() + static_cast<std::ptrdiff_t>(i));
    pend(prev);
    pend(p[i + 1]);
    return accept(i, static_cast<long>(i) - 1, true);
}

bool LocalSearch::replaceAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const int prev = i == 0 ? -1 : p[i - 1];
    const bool hasNext = i + 1 < p.size();
    const int here = p[i];
    const double out = leg(prev, here) + (hasNext ? leg(here, p[i + 1]) : 0.0);
    // Other sites of the task this position works for, not already in its
    // segment (those would make the visit a repeat).
    const std::size_t row = static_cast<std::size_t>(owner_[i]) * static_cast<std::size_t>(costs_->numSites());
    for (int s : alternatives_[static_cast<std::size_t>(owner_[i])]) {
        if (s == here || inSegment_[row + static_cast<std::size_t>(s)]) continue;
        if (tryReplace(i, s, out)) return true;
    }
    return false;
}

bool LocalSearch::tryReplace(std::size_t i, int s, double out) {
    const std::vector<int>& p = *plan_;
    const int prev = i == 0 ? -1 : p[i - 1];
    const bool hasNext = i + 1 < p.size();
    const double delta = leg(prev, s) + (hasNext ? leg(s, p[i + 1]) : 0.0) - out;
    if (!better(delta)) return false;
    buf_.assign(p.begin(), p.end());
    buf_[i] = s;
    pend(prev);
    pend(s);
    if (hasNext) pend(p[i + 1]);
    return accept(i, static_cast<long>(i));
}

bool LocalSearch::insertAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const int prev = i == 0 ? -1 : p[i - 1];
    const int* v = vias(prev, p[i]);
    for (int q = 0; q < kVias && v[q] >= 0; ++q) {
        buf_.assign(p.begin(), p.end());
        buf_.insert(buf_.begin() + static_cast<std::ptrdiff_t>(i), v[q]);
        pend(prev);
        pend(v[q]);
        pend(p[i]);
        if (accept(i, static_cast<long>(i))) return true;
    }
    return false;
}

void LocalSearch::buildRunMove(std::size_t i, std::size_t len, std::size_t g, bool rev) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size(), last = i + len - 1;
    const auto run = [&] {
        if (rev)
            for (std::size_t z = last + 1; z-- > i;) buf_.push_back(p[z]);
        else
            for (std::size_t z = i; z <= last; ++z) buf_.push_back(p[z]);
    };
    buf_.clear();
    for (std::size_t q = 0; q < L; ++q) {
        if (q >= i && q <= last) continue;
        if (buf_.size() == g) run();
        buf_.push_back(p[q]);
    }
    if (buf_.size() == g) run();
}

bool LocalSearch::tryRunMove(std::size_t i, std::size_t len, std::size_t g, bool rev, double removeGain, double inner,
                             double innerRev) {
    if (g == i) return false;
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size(), last = i + len - 1, R = L - len;
    // Gap g of the plan without the run: between r[g-1] and r[g].
    const int a = g == 0 ? -1 : (g - 1 < i ? p[g - 1] : p[g - 1 + len]);
    const bool hasB = g < R;
    const int b = hasB ? (g < i ? p[g] : p[g + len]) : -1;
    const double base = hasB ? leg(a, b) : 0.0;
    const int first = rev ? p[last] : p[i], end = rev ? p[i] : p[last];
    const double add = leg(a, first) + (rev ? innerRev : inner) + (hasB ? leg(end, b) : 0.0) - base;
    if (!better(add - removeGain)) return false;
    buildRunMove(i, len, g, rev);
    if (i > 0) pend(p[i - 1]);
    if (last + 1 < L) pend(p[last + 1]);
    pend(p[i]);
    pend(p[last]);
    pend(a);
    pend(b);
    const long lastChanged = static_cast<long>(g < i ? last : g + len - 1);
    return accept(std::min(g, i), lastChanged, false, true);
}

LocalSearch::SegmentOut LocalSearch::segmentOut(std::size_t i, std::size_t len) const {
    const std::vector<int>& p = *plan_;
    SegmentOut s;
    s.last = i + len - 1;
    s.pp = i == 0 ? -1 : p[i - 1];
    s.hasNext = s.last + 1 < p.size();
    for (std::size_t q = i; q < s.last; ++q) {
        s.inner += leg(p[q], p[q + 1]);
        s.innerRev += leg(p[q + 1], p[q]);
    }
    s.removeGain =
        leg(s.pp, p[i]) + s.inner + (s.hasNext ? leg(p[s.last], p[s.last + 1]) - leg(s.pp, p[s.last + 1]) : 0.0);
    return s;
}

bool LocalSearch::orOptAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    for (std::size_t len = 1; len <= 3 && i + len <= L; ++len) {
        const SegmentOut out = segmentOut(i, len);
        const std::size_t R = L - len;
        for (std::size_t g = 0; g <= R; ++g)
            for (int rev = 0; rev < (len > 1 ? 2 : 1); ++rev)
                if (tryRunMove(i, len, g, rev != 0, out.removeGain, out.inner, out.innerRev)) return true;
    }
    return false;
}

bool LocalSearch::twoOptAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    const int prev = i == 0 ? -1 : p[i - 1];
    double fwd = 0.0, rev = 0.0;
    for (std::size_t j = i + 1; j < L; ++j) {
        fwd += leg(p[j - 1], p[j]);
        rev += leg(p[j], p[j - 1]);
        const bool hasNext = j + 1 < L;
        const double delta = leg(prev, p[j]) + rev + (hasNext ? leg(p[i], p[j + 1]) : 0.0) - leg(prev, p[i]) - fwd -
                             (hasNext ? leg(p[j], p[j + 1]) : 0.0);
        if (!better(delta)) continue;
        buf_.assign(p.begin(), p.end());
        std::reverse(buf_.begin() + static_cast<std::ptrdiff_t>(i), buf_.begin() + static_cast<std::ptrdiff_t>(j + 1));
        if (accept(i, static_cast<long>(j))) return true;
    }
    return false;
}

bool LocalSearch::swapAt(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    const int before = i == 0 ? -1 : p[i - 1];
    const int here = p[i];
    for (std::size_t j = i + 2; j < L; ++j) {  // adjacent swaps are 2-opt moves
        const int there = p[j];
        if (there == here) continue;
        const bool hasNext = j + 1 < L;
        const double after = hasNext ? leg(there, p[j + 1]) : 0.0;
        const double afterNew = hasNext ? leg(here, p[j + 1]) : 0.0;
        const double delta = leg(before, there) + leg(there, p[i + 1]) + leg(p[j - 1], here) + afterNew -
                             leg(before, here) - leg(here, p[i + 1]) - leg(p[j - 1], there) - after;
        if (!better(delta)) continue;
        buf_.assign(p.begin(), p.end());
        std::swap(buf_[i], buf_[j]);
        if (accept(i, static_cast<long>(j))) return true;
    }
    return false;
}

// ---- Large missions: candidate moves driven by a queue of sites ----------

bool LocalSearch::improveQueued(const std::vector<int>* reference, Deadline* deadline) {
    // An earlier search stopped by its deadline may have left sites queued.
    for (; queueSize_ > 0; --queueSize_, queueHead_ = (queueHead_ + 1) % queue_.size())
        queued_[static_cast<std::size_t>(queue_[queueHead_])] = 0;
    queueHead_ = 0;
    const std::vector<int>& plan = *plan_;
    if (reference) {
        // Sites whose predecessor or successor differs from the reference's
        // (a site visited more than once is always looked at).
        const std::size_t n = static_cast<std::size_t>(costs_->numSites());
        refPred_.assign(n, -2);
        refSucc_.assign(n, -2);
        const std::vector<int>& r = *reference;
        for (std::size_t q = 0; q < r.size(); ++q) {
            const std::size_t s = static_cast<std::size_t>(r[q]);
            const int pred = q == 0 ? -1 : r[q - 1], succ = q + 1 < r.size() ? r[q + 1] : -4;
            if (refPred_[s] == -2) {
                refPred_[s] = pred;
                refSucc_[s] = succ;
            } else {
                refPred_[s] = refSucc_[s] = -3;
            }
        }
        for (std::size_t q = 0; q < plan.size(); ++q) {
            const std::size_t s = static_cast<std::size_t>(plan[q]);
            const int pred = q == 0 ? -1 : plan[q - 1], succ = q + 1 < plan.size() ? plan[q + 1] : -4;
            if (refPred_[s] != pred || refSucc_[s] != succ) push(plan[q]);
        }
    } else {
        for (int s : plan) push(s);
    }
    bool changed = false, stopped = false;
    const std::uint64_t lookWork = 8 * static_cast<std::uint64_t>(cand_->k()) + 1;
    while (queueSize_ > 0 && !stopped) {
        const int x = queue_[queueHead_];
        queueHead_ = (queueHead_ + 1) % queue_.size();
        --queueSize_;
        queued_[static_cast<std::size_t>(x)] = 0;
        stopped = tick(deadline, lookWork);
        for (bool again = true; again && !stopped;) {
            again = false;
            for (int j = posHead_[static_cast<std::size_t>(x)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)])
                if (movesAtLarge(static_cast<std::size_t>(j))) {
                    again = changed = true;
                    stopped = tick(deadline, static_cast<std::uint64_t>(plan_->size()) + 1);
                    break;
                }
        }
    }
    return changed;
}

bool LocalSearch::mayDelete(std::size_t i) const {
    // A delete is verified (O(plan length)) only where it can be valid: a
    // site visited more than once, a visit its task has no use for, or one
    // of a small task (a cluster's) whose segment holds another of its
    // sites. The only visit to a site a large task names (a tour's) is
    // never removable from a conjunction, and rarely otherwise; the
    // post-processing's deletes still look at it.
    const std::vector<int>& p = *plan_;
    const int s = p[i];
    if (posHead_[static_cast<std::size_t>(s)] != static_cast<int>(i) || posNext_[i] >= 0) return true;
    const int t = owner_[i];
    if (mission_->localAtom(t, s) < 0) return true;
    const std::vector<int>& alt = alternatives_[static_cast<std::size_t>(t)];
    if (alt.size() > 2 * static_cast<std::size_t>(cand_->k())) return false;
    const std::size_t row = static_cast<std::size_t>(t) * static_cast<std::size_t>(costs_->numSites());
    for (int a : alt)
        if (a != s && inSegment_[row + static_cast<std::size_t>(a)]) return true;
    return false;
}

bool LocalSearch::movesAtLarge(std::size_t i) {
    return (mayDelete(i) && deleteAt(i)) || replaceLarge(i) || orOptLarge(i) || twoOptLarge(i) || threeOptLarge(i) ||
           (!metric_ && insertAt(i));
}

bool LocalSearch::replaceInGroup(std::size_t i, int group) {
    // Another site of the same group, not visited anywhere: when the group
    // had only this visit, the segment still covers every group and (being
    // the group's only visit) completes where it did: priced in O(1),
    // adopted without a verification. Otherwise verified.
    const std::vector<int>& p = *plan_;
    const std::size_t t = static_cast<std::size_t>(owner_[i]);
    const int prev = i == 0 ? -1 : p[i - 1];
    const bool hasNext = i + 1 < p.size();
    const int here = p[i];
    const double out = leg(prev, here) + (hasNext ? leg(here, p[i + 1]) : 0.0);
    const bool sole = groupVisits_[static_cast<std::size_t>(group)] == 1 && count_[static_cast<std::size_t>(here)] == 1;
    const std::size_t row = t * static_cast<std::size_t>(costs_->numSites());
    for (int s : groupMembers_[static_cast<std::size_t>(group)]) {
        if (s == here || inSegment_[row + static_cast<std::size_t>(s)]) continue;
        const double delta = leg(prev, s) + (hasNext ? leg(s, p[i + 1]) : 0.0) - out;
        if (!better(delta)) continue;
        buf_.assign(p.begin(), p.end());
        buf_[i] = s;
        pend(prev);
        pend(s);
        if (hasNext) pend(p[i + 1]);
        if (sole && count_[static_cast<std::size_t>(s)] == 0) {
            // Priced and adopted like a reordering (the site's chain is its
            // position); then what a reordering keeps and a replace does not.
            if (!acceptPermutation(i, i)) continue;
            posHead_[static_cast<std::size_t>(here)] = -1;
            count_[static_cast<std::size_t>(here)] = 0;
            count_[static_cast<std::size_t>(s)] = 1;
            inSegment_[row + static_cast<std::size_t>(here)] = 0;
            const std::size_t q = row + static_cast<std::size_t>(s);
            inSegment_[q] = 1;
            marked_.push_back(q);
            return true;
        }
        if (accept(i, static_cast<long>(i))) return true;
    }
    if (!sole) return false;
    return relocateInGroup(i, group, out - (hasNext ? leg(prev, p[i + 1]) : 0.0));
}

bool LocalSearch::relocateInGroup(std::size_t i, int group, double removeGain) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    const std::size_t t = static_cast<std::size_t>(owner_[i]);
    const std::size_t row = t * static_cast<std::size_t>(costs_->numSites());
    const long I = static_cast<long>(i);
    const int here = p[i];
    for (int s : groupMembers_[static_cast<std::size_t>(group)]) {
        if (s == here || inSegment_[row + static_cast<std::size_t>(s)]) continue;
        const int* c = cand_->of(s);
        for (int q = 0; q < cand_->count(s); ++q) {
            const int u = c[q];
            // A new edge to a near site: shorter than what taking i out saves.
            if (!(near(s, u) < removeGain)) break;
            if (u == here) continue;
            for (int j = posHead_[static_cast<std::size_t>(u)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)]) {
                for (int side = 0; side < 2; ++side) {
                    // The gap before or after u in the plan without i: between
                    // positions a and b of the plan (a = -1: the start).
                    long a = side == 0 ? j - 1 : j, b = side == 0 ? j : j + 1;
                    if (a == I) --a;
                    if (b == I) ++b;
                    if (a == I - 1 && b == I + 1) continue;  // i's own gap: replaceInGroup's move
                    const int ua = a < 0 ? -1 : p[static_cast<std::size_t>(a)];
                    const bool hasB = b < static_cast<long>(L);
                    const int ub = hasB ? p[static_cast<std::size_t>(b)] : -1;
                    const double in = leg(ua, s) + (hasB ? leg(s, ub) - leg(ua, ub) : 0.0);
                    if (!better(in - removeGain)) continue;
                    // The visit at i moved to that gap (an or-opt of one),
                    // then replaced by s.
                    const std::size_t at =
                        static_cast<std::size_t>(a < I ? a + 1 : a);  // the gap in the plan without i
                    buildRunMove(i, 1, at, false);
                    buf_[at] = s;
                    pend(i == 0 ? -1 : p[i - 1]);
                    if (i + 1 < L) pend(p[i + 1]);
                    pend(s);
                    pend(ua);
                    pend(ub);
                    if (accept(std::min(i, at), static_cast<long>(std::max(i, at)))) return true;
                }
            }
        }
    }
    return false;
}

bool LocalSearch::replaceLarge(std::size_t i) {
    const std::size_t t = static_cast<std::size_t>(owner_[i]);
    if (groupBase_[t] >= 0) {
        const int g = groupOfSite(static_cast<int>(t), (*plan_)[i]);
        if (g >= 0) return replaceInGroup(i, g);
    }
    // A task of few sites: all of them; of many (a tour's): the candidates
    // of the neighbours, the only ones likely to be cheaper.
    if (alternatives_[t].size() <= 2 * static_cast<std::size_t>(cand_->k())) return replaceAt(i);
    const std::vector<int>& p = *plan_;
    const int prev = i == 0 ? -1 : p[i - 1];
    const bool hasNext = i + 1 < p.size();
    const int here = p[i];
    const double out = leg(prev, here) + (hasNext ? leg(here, p[i + 1]) : 0.0);
    const std::size_t row = t * static_cast<std::size_t>(costs_->numSites());
    for (int side = 0; side < (hasNext ? 2 : 1); ++side) {
        const int around = side == 0 ? prev : p[i + 1];
        const int* c = cand_->of(around);
        for (int q = 0; q < cand_->count(around); ++q) {
            const int s = c[q];
            if (s == here || inSegment_[row + static_cast<std::size_t>(s)] ||
                mission_->localAtom(static_cast<int>(t), s) < 0)
                continue;
            if (tryReplace(i, s, out)) return true;
        }
    }
    return false;
}

bool LocalSearch::orOptLarge(std::size_t i) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    for (std::size_t len = 1; len <= 3 && i + len <= L; ++len) {
        const SegmentOut out = segmentOut(i, len);
        const std::size_t last = out.last;
        const double inner = out.inner, innerRev = out.innerRev, removeGain = out.removeGain;
        const int revs = len > 1 ? 2 : 1;
        const std::size_t R = L - len;
        // The ends of the plan, then the gaps next to the candidates of the
        // run's ends (a new edge to a near site: the gain criterion of
        // neighbour-list or-opt, d(end, candidate) < the removal's gain).
        for (std::size_t g : {std::size_t{0}, R})
            for (int rev = 0; rev < revs; ++rev)
                if (tryRunMove(i, len, g, rev != 0, removeGain, inner, innerRev)) return true;
        for (int e = 0; e < (len > 1 ? 2 : 1); ++e) {
            const int end = e == 0 ? p[i] : p[last];
            const int* c = cand_->of(end);
            for (int q = 0; q < cand_->count(end); ++q) {
                const int s = c[q];
                if (!(near(end, s) < removeGain)) break;
                for (int j = posHead_[static_cast<std::size_t>(s)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)]) {
                    const std::size_t J = static_cast<std::size_t>(j);
                    if (J >= i && J <= last) continue;
                    const std::size_t jr = J < i ? J : J - len;
                    for (std::size_t g : {jr, jr + 1})
                        for (int rev = 0; rev < revs; ++rev)
                            if (tryRunMove(i, len, g, rev != 0, removeGain, inner, innerRev)) return true;
                }
            }
        }
    }
    return false;
}

bool LocalSearch::tryReverse(std::size_t l, std::size_t r) {
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    const int prev = l == 0 ? -1 : p[l - 1];
    const bool hasNext = r + 1 < L;
    const double before = leg(prev, p[l]) + forward(l, r) + (hasNext ? leg(p[r], p[r + 1]) : 0.0);
    const double after = leg(prev, p[r]) + backward(l, r) + (hasNext ? leg(p[l], p[r + 1]) : 0.0);
    if (!better(after - before)) return false;
    buf_.assign(p.begin(), p.end());
    std::reverse(buf_.begin() + static_cast<std::ptrdiff_t>(l), buf_.begin() + static_cast<std::ptrdiff_t>(r + 1));
    pend(prev);
    pend(p[l]);
    pend(p[r]);
    if (hasNext) pend(p[r + 1]);
    return accept(l, static_cast<long>(r), false, true);
}

bool LocalSearch::twoOptLarge(std::size_t i) {
    // 2-opt moves that make the site at i adjacent to one of its candidates
    // (either way round), and those that make it the first or the last visit.
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    const int x = p[i];
    const double dPred = leg(i == 0 ? -1 : p[i - 1], x), dSucc = i + 1 < L ? leg(x, p[i + 1]) : 0.0;
    const double limit = std::max(dPred, dSucc);
    if (i > 0 && tryReverse(0, i)) return true;
    if (i + 1 < L && tryReverse(i, L - 1)) return true;
    if (i + 2 < L && tryReverse(i + 1, L - 1)) return true;
    const int* c = cand_->of(x);
    for (int q = 0; q < cand_->count(x); ++q) {
        const int s = c[q];
        if (!(near(x, s) < limit)) break;
        for (int j = posHead_[static_cast<std::size_t>(s)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)]) {
            const std::size_t J = static_cast<std::size_t>(j);
            if (J > i + 1) {
                if (tryReverse(i + 1, J) || tryReverse(i, J - 1)) return true;
            } else if (J + 1 < i) {
                if (tryReverse(J + 1, i) || tryReverse(J, i - 1)) return true;
            }
        }
    }
    return false;
}

void LocalSearch::appendRun(std::size_t l, std::size_t r, bool rev) {
    const std::vector<int>& p = *plan_;
    if (rev)
        for (std::size_t q = r; q-- > l;) buf_.push_back(p[q]);
    else
        buf_.insert(buf_.end(), p.begin() + static_cast<std::ptrdiff_t>(l), p.begin() + static_cast<std::ptrdiff_t>(r));
}

bool LocalSearch::tryThreeOpt(std::size_t x, std::size_t y, std::size_t z, int type) {
    // Segments A = [0, x), B = [x, y), C = [y, z), D = [z, L): A's last
    // visit (or the start) a, B's ends b1 b2, C's c1 c2, D's first d (none
    // when z = L: the plan then ends with the reconnected part).
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    // Only inside one task's segment: a reordering across a task boundary
    // visits a later task's sites before an earlier one completes and is
    // nearly always invalid (random missions of small tasks: 6.2 million
    // rejected verifications against 9,869 kept moves, a test's run time
    // 3.8 -> 14.8 s); 2-opt and or-opt still try those moves.
    if (owner_[x] != owner_[z - 1]) return false;
    const int a = x == 0 ? -1 : p[x - 1], b1 = p[x], b2 = p[y - 1], c1 = p[y], c2 = p[z - 1];
    const bool hasD = z < L;
    const int d = hasD ? p[z] : -1;
    const auto toD = [&](int u) { return hasD ? leg(u, d) : 0.0; };
    const double old = leg(a, b1) + leg(b2, c1) + toD(c2);
    // Reversing a segment changes its inner cost on asymmetric costs: the
    // prefix sums give both directions in O(1).
    const double flipB = backward(x, y - 1) - forward(x, y - 1), flipC = backward(y, z - 1) - forward(y, z - 1);
    double now = 0.0;
    switch (type) {
        case 0:
            now = leg(a, c1) + leg(c2, b1) + toD(b2);
            break;
        case 1:
            now = leg(a, c2) + flipC + leg(c1, b1) + toD(b2);
            break;
        case 2:
            now = leg(a, c1) + leg(c2, b2) + flipB + toD(b1);
            break;
        default:
            now = leg(a, b2) + flipB + leg(b1, c2) + flipC + toD(c1);
            break;
    }
    if (!better(now - old)) return false;
    // The new order: C then B (types 0 to 2) or B then C (type 3), each
    // reversed or not.
    const bool revB = type >= 2, revC = type == 1 || type == 3;
    buf_.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(x));
    if (type == 3) {
        appendRun(x, y, revB);
        appendRun(y, z, revC);
    } else {
        appendRun(y, z, revC);
        appendRun(x, y, revB);
    }
    appendRun(z, L, false);
    pend(a);
    pend(b1);
    pend(b2);
    pend(c1);
    pend(c2);
    pend(d);
    // A reordering of positions [x, z): adopted without a verification
    // inside one segment of a conjunction of groups, verified otherwise.
    return accept(x, static_cast<long>(z - 1), false, true);
}

bool LocalSearch::threeOptLarge(std::size_t i) {
    // Lin-Kernighan's sequential search to depth 3 from t1 = the site at i:
    // remove a plan edge (t1, t2), add (t2, t3) with t3 a candidate of t2
    // (gain g1 = c(t1, t2) - c(t2, t3) > 0), remove an edge (t3, t4) of t3,
    // add (t4, t5) with t5 a candidate of t4 (g1 + c(t3, t4) - c(t4, t5) >
    // 0), remove an edge (t5, t6) of t5 and close with (t6, t1). Of the
    // ways to close, the four pure 3-opt reconnections of the three cuts
    // (tryThreeOpt) give a plan; the others a cycle. Depth 2 (2-opt) and
    // the moves of runs of up to 3 visits are tried before (twoOptLarge,
    // orOptLarge); this finds the moves of longer segments, reversed or
    // not, and the double reversals. An edge is a cut q between positions
    // q - 1 and q (cut 0 leaves the start, cut L is the plan's open end);
    // endpoint 2 q is its left end, 2 q + 1 its right end.
    const std::vector<int>& p = *plan_;
    const std::size_t L = p.size();
    if (L < 3) return false;
    // (Endpoint sites: endSite; removed legs: cutLeg; added ones: addedLeg.)
    // Endpoints e1 .. e6 with (e2, e3), (e4, e5), (e6, e1) added: which pure
    // reconnection of the sorted cuts that is, if any.
    const auto close = [&](std::size_t e1, std::size_t e2, std::size_t e3, std::size_t e4, std::size_t e5,
                           std::size_t e6) {
        std::size_t cut[3] = {e1 / 2, e3 / 2, e5 / 2};
        std::sort(cut, cut + 3);
        const auto label = [&](std::size_t e) {
            const std::size_t q = e / 2;
            return 2 * static_cast<int>(q == cut[0] ? 0 : (q == cut[1] ? 1 : 2)) + static_cast<int>(e % 2);
        };
        int partner[6];
        const std::size_t ends[6] = {e2, e3, e4, e5, e6, e1};
        for (int q = 0; q < 6; q += 2) {
            partner[label(ends[q])] = label(ends[q + 1]);
            partner[label(ends[q + 1])] = label(ends[q]);
        }
        // Labels: a = 0, b1 = 1, b2 = 2, c1 = 3, c2 = 4, d = 5.
        int type = -1;
        if (partner[0] == 3 && partner[1] == 4)
            type = 0;  // a-c1 c2-b1 b2-d: A C B D
        else if (partner[0] == 4 && partner[1] == 3)
            type = 1;  // a-c2 c1-b1 b2-d: A C' B D
        else if (partner[0] == 3 && partner[1] == 5)
            type = 2;  // a-c1 c2-b2 b1-d: A C B' D
        else if (partner[0] == 2 && partner[1] == 4)
            type = 3;  // a-b2 b1-c2 c1-d: A B' C' D
        return type >= 0 && tryThreeOpt(cut[0], cut[1], cut[2], type);
    };
    for (std::size_t side = 0; side < 2; ++side) {
        const std::size_t X = i + side;  // t1 is the right end of cut i, the left end of cut i + 1
        const std::size_t e1 = side == 0 ? 2 * X + 1 : 2 * X, e2 = e1 ^ 1;
        const int t2 = endSite(e2);
        if (t2 == kNoSite) continue;
        const double g0 = cutLeg(X);
        const int* c3 = cand_->of(t2);
        for (int u = 0; u < cand_->count(t2); ++u) {
            const int t3 = c3[u];
            const double g1 = g0 - addedLeg(t2, t3);
            if (!(g1 > 0.0)) break;  // nearest first: no later candidate gains
            for (int j = posHead_[static_cast<std::size_t>(t3)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)]) {
                for (std::size_t s3 = 0; s3 < 2; ++s3) {
                    const std::size_t Y = static_cast<std::size_t>(j) + s3;
                    if (Y == X) continue;
                    // The positions between the two cuts are reordered:
                    // they must lie in one segment (see tryThreeOpt).
                    if (owner_[std::min(X, Y)] != owner_[std::max(X, Y) - 1]) continue;
                    const std::size_t e3 = s3 == 0 ? 2 * Y + 1 : 2 * Y, e4 = e3 ^ 1;
                    const int t4 = endSite(e4);
                    if (t4 == kNoSite) continue;
                    const double g1y = g1 + cutLeg(Y);
                    const int* c5 = cand_->of(t4);
                    for (int w = 0; w < cand_->count(t4); ++w) {
                        const int t5 = c5[w];
                        if (!(g1y - addedLeg(t4, t5) > 0.0)) break;
                        for (int k = posHead_[static_cast<std::size_t>(t5)]; k >= 0;
                             k = posNext_[static_cast<std::size_t>(k)])
                            for (std::size_t s5 = 0; s5 < 2; ++s5) {
                                const std::size_t Z = static_cast<std::size_t>(k) + s5;
                                if (Z == X || Z == Y) continue;
                                const std::size_t e5 = s5 == 0 ? 2 * Z + 1 : 2 * Z;
                                if (close(e1, e2, e3, e4, e5, e5 ^ 1)) return true;
                                // On past depth 3 (the cuts in one segment,
                                // as for the reconnections above).
                                if (owner_[std::min({X, Y, Z})] != owner_[std::max({X, Y, Z}) - 1]) continue;
                                const std::size_t ends[6] = {e1, e2, e3, e4, e5, e5 ^ 1};
                                std::copy(ends, ends + 6, deepEnd_);
                                if (deepen(3, g1y - addedLeg(t4, t5) + cutLeg(Z))) return true;
                            }
                    }
                }
            }
        }
    }
    return false;
}

bool LocalSearch::deepen(int level, double gain) {
    const int t = endSite(deepEnd_[2 * level - 1]);
    if (t == kNoSite) return false;
    const std::size_t L = plan_->size();
    std::size_t lo = L, hi = 0;
    for (int q = 0; q < level; ++q) {
        lo = std::min(lo, deepEnd_[2 * q] / 2);
        hi = std::max(hi, deepEnd_[2 * q] / 2);
    }
    // The next edge removed: of the two plan edges at each candidate of t
    // (nearest first, while the gain stays positive), the one that leaves
    // the greatest gain, as Lin and Kernighan choose past the first levels.
    double bestGain = 0.0;
    std::size_t bestEnd = 0;
    bool found = false;
    const int* c = cand_->of(t);
    for (int u = 0; u < cand_->count(t); ++u) {
        const int s = c[u];
        const double g = gain - addedLeg(t, s);
        if (!(g > 0.0)) break;
        for (int j = posHead_[static_cast<std::size_t>(s)]; j >= 0; j = posNext_[static_cast<std::size_t>(j)])
            for (std::size_t side = 0; side < 2; ++side) {
                const std::size_t Y = static_cast<std::size_t>(j) + side;
                bool taken = false;
                for (int q = 0; q < level && !taken; ++q) taken = deepEnd_[2 * q] / 2 == Y;
                // All cuts in one segment (see tryThreeOpt).
                if (taken || owner_[std::min(lo, Y)] != owner_[std::max(hi, Y) - 1]) continue;
                const double next = g + cutLeg(Y);
                if (!found || next > bestGain) {
                    found = true;
                    bestGain = next;
                    bestEnd = side == 0 ? 2 * Y + 1 : 2 * Y;
                }
            }
    }
    if (!found) return false;
    deepEnd_[2 * level] = bestEnd;
    deepEnd_[2 * level + 1] = bestEnd ^ 1;
    const int last = endSite(bestEnd ^ 1);
    if (bestGain - (last == kNoSite ? 0.0 : addedLeg(last, endSite(deepEnd_[0]))) > 0.0 && closeDeep(level + 1))
        return true;
    return level + 1 < kDeepest && deepen(level + 1, bestGain);
}

bool LocalSearch::closeDeep(int k) {
    // Segments S0 = [0, c0), S1 = [c0, c1), ..., Sk = [c(k-1), L) of the
    // sorted cuts c; label 2m + 1 is the right end of Sm, 2m its left end
    // (S0 has no left label: the start; Sk no right one: the open end).
    // From S0's right end the added edges and the segments make a walk;
    // the move gives a plan when it passes every inner segment before it
    // reaches Sk.
    const std::vector<int>& p = *plan_;
    std::size_t cut[kDeepest];
    for (int q = 0; q < k; ++q) {  // (sorted by insertion: k <= kDeepest)
        int at = q;
        for (; at > 0 && cut[at - 1] > deepEnd_[2 * q] / 2; --at) cut[at] = cut[at - 1];
        cut[at] = deepEnd_[2 * q] / 2;
    }
    const auto label = [&](std::size_t e) {
        const std::size_t q = e / 2;
        const int j = static_cast<int>(std::find(cut, cut + k, q) - cut);
        return e % 2 == 0 ? 2 * j + 1 : 2 * j + 2;
    };
    const auto siteOf = [&](int l) { return l % 2 == 1 ? endSite(2 * cut[l / 2]) : endSite(2 * cut[l / 2 - 1] + 1); };
    int partner[2 * kDeepest + 2];
    for (int q = 0; q < k; ++q) {
        const int a = label(deepEnd_[2 * q + 1]), b = label(deepEnd_[(2 * q + 2) % (2 * k)]);
        partner[a] = b;
        partner[b] = a;
    }
    int seg[kDeepest];
    bool rev[kDeepest];
    int count = 0;
    double now = 0.0, old = 0.0;
    for (int cur = 1;;) {
        const int next = partner[cur];
        const int b = siteOf(next);
        if (b != kNoSite) now += leg(siteOf(cur), b);
        const int m = next / 2;
        if (m == k) break;
        if (m == 0 || count == k - 1) return false;  // (a cycle: never here)
        const bool r = next % 2 == 1;
        now += r ? backward(cut[m - 1], cut[m] - 1) : forward(cut[m - 1], cut[m] - 1);
        seg[count] = m;
        rev[count] = r;
        ++count;
        cur = r ? 2 * m : 2 * m + 1;
    }
    if (count != k - 1) return false;
    for (int q = 0; q < k; ++q) old += cutLeg(cut[q]);
    for (int m = 1; m < k; ++m) old += forward(cut[m - 1], cut[m] - 1);
    if (!better(now - old)) return false;
    buf_.assign(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(cut[0]));
    for (int q = 0; q < count; ++q) appendRun(cut[seg[q] - 1], cut[seg[q]], rev[q]);
    appendRun(cut[k - 1], p.size(), false);
    for (int q = 0; q < 2 * k; ++q) pend(endSite(deepEnd_[q]));
    // A reordering of positions [c0, c(k-1)), in one segment (deepen).
    return accept(cut[0], static_cast<long>(cut[k - 1]) - 1, false, true);
}

}  // namespace missionplan
