// Persistence of the Rips 2-skeleton over Z/2 (ALGORITHMS.md sections 3.2-3.4).
//
// Why the optimised path gives the plain path's pairs. The pairing of a filtration (a total order
// of simplices) is unique: any reduction of the boundary matrix that only adds columns to later
// columns yields the same pivots. Reducing the coboundary matrix instead - columns = edges from
// youngest to oldest, pivot of a column = its oldest triangle - is the standard reduction of the
// anti-transposed boundary matrix, and its pivot pairs are exactly the homology pairs (pairing
// duality, de Silva, Morozov and Vejdemo-Johansson, "Dualities in persistent (co)homology", 2011).
// Three shortcuts do not change the result:
// - clearing: a forest edge is paired with a vertex in degree 0, so its degree-1 column reduces
//   to zero and is skipped (Chen and Kerber, "Persistent homology computation with a twist");
// - apparent pairs: if t is the oldest triangle of e and e the youngest edge of t, (e, t) is a
//   pair of every reduction (Bauer, "Ripser", 2021, section 3.5). With triangles ordered by
//   (longest edge, apex), this is the triangle with longest edge e and the smallest apex;
// - emergent pairs: a column whose pivot is nobody's pivot yet is reduced.
// The apparent columns are final from the start, and so are the columns of earlier batches:
// reducing a batch's columns against them in parallel makes exactly the additions the standard
// reduction would make, in the same order, so only the conflicts inside a batch are left to a
// sequential pass (see reduce_optimised).
// Negative edges never have a triangle with them as longest edge (the two other edges are older
// and already connect the endpoints), so every such triangle belongs to a positive edge.
#include <holes3d/core/persistence.h>

#include <holes3d/internal/disjoint_sets.h>

#include "parallel_for.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d {

namespace {

constexpr Point_id no_apex = std::numeric_limits<Point_id>::max();

/// Section 3.2: union-find in filtration order. Returns 1 for positive edges, 0 for forest edges.
std::vector<char> classify_edges(const Rips_complex_2& complex, Persistence& result)
{
  const auto& edges = complex.edges();
  std::vector<char> positive(edges.size(), 0);
  internal::Disjoint_sets<Point_id> components(complex.number_of_vertices());
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (components.unite(edges[e].u, edges[e].v))
      result.forest_edges.push_back(static_cast<Edge_id>(e));
    else
      positive[e] = 1;
  }
  result.betti_0 = complex.number_of_vertices() - result.forest_edges.size();
  return positive;
}

// ------------------------------------------------------------------ plain (thesis) reduction

void reduce_plain(const Rips_complex_2& complex, const std::vector<char>& positive,
                  Persistence& result)
{
  const std::vector<Rips_triangle> triangles = complex.triangles_in_filtration_order();
  std::vector<std::array<Edge_id, 3>> edges_of;
  edges_of.reserve(triangles.size());
  for (const Rips_triangle& t : triangles)
    edges_of.push_back(t.edges);
  const Positive_edge_reduction reduction =
      reduce_positive_edge_sets(edges_of, std::vector<bool>(positive.begin(), positive.end()));
  for (std::size_t t = 0; t < triangles.size(); ++t)
    if (reduction.killed_edge[t])
      result.pairs.push_back(Persistence_pair{*reduction.killed_edge[t], triangles[t].key});
  std::sort(result.pairs.begin(), result.pairs.end(),
            [](const Persistence_pair& a, const Persistence_pair& b) { return a.edge < b.edge; });
  result.number_of_triangles = triangles.size();
}

} // namespace

Positive_edge_reduction
reduce_positive_edge_sets(const std::vector<std::array<Edge_id, 3>>& triangles,
                          const std::vector<bool>& positive)
{
  Positive_edge_reduction result;
  result.killed_edge.resize(triangles.size());
  // stored[i]: the cycle lambda^i kept at T[i]; empty while edge i is unpaired.
  result.stored.resize(positive.size());
  std::vector<Edge_id> lambda, sum;
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    lambda.clear();
    for (Edge_id e : triangles[t]) {
      if (e >= positive.size())
        throw std::invalid_argument("reduce_positive_edge_sets: triangle " + std::to_string(t) +
                                    " names edge " + std::to_string(e) + " of " +
                                    std::to_string(positive.size()));
      if (positive[e])
        lambda.push_back(e);
    }
    std::sort(lambda.begin(), lambda.end());
    while (!lambda.empty()) {
      const Edge_id i = lambda.back();
      if (result.stored[i].empty()) {
        result.stored[i] = lambda;
        result.killed_edge[t] = i;
        break;
      }
      sum.clear();
      std::set_symmetric_difference(lambda.begin(), lambda.end(), result.stored[i].begin(),
                                    result.stored[i].end(), std::back_inserter(sum));
      lambda.swap(sum);
    }
  }
  return result;
}

namespace {

// ------------------------------------------------------------------ optimised (cohomology)

/// A triangle key as one integer with the same order: (max_edge, apex) lexicographically.
using Key = std::uint64_t;
constexpr Key no_key = std::numeric_limits<Key>::max(); // max_edge is below 2^32 - 1

Key encode(const Triangle_key& t)
{
  return (Key(t.max_edge) << 32) | t.apex;
}
Triangle_key decode(Key k)
{
  return Triangle_key{static_cast<Edge_id>(k >> 32), static_cast<Point_id>(k & 0xffffffffu)};
}

/// Asks for the cache line at p ahead of its use (a hint only).
void prefetch(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p);
#else
  (void)p;
#endif
}

/// Pivot -> stored column, open addressing with linear probing. Only the columns that went
/// through the reduction are here; apparent pivots are recognised from the per-edge apex array.
class Pivot_table
{
public:
  explicit Pivot_table(std::size_t expected)
  {
    std::size_t capacity = 16;
    shift_ = 60;
    while (capacity < 2 * expected) {
      capacity *= 2;
      --shift_;
    }
    keys_.assign(capacity, no_key);
    values_.resize(capacity);
    mask_ = capacity - 1;
  }
  /// The column stored for pivot k, or none.
  std::uint32_t find(Key k) const
  {
    for (std::size_t slot = hash(k);; slot = (slot + 1) & mask_) {
      if (keys_[slot] == k)
        return values_[slot];
      if (keys_[slot] == no_key)
        return none;
    }
  }
  /// Asks for the slot where k would be found.
  void prefetch_slot(Key k) const { prefetch(&keys_[hash(k)]); }
  /// Inserts k -> value unless k is present; returns whether it was inserted.
  bool insert_if_absent(Key k, std::uint32_t value)
  {
    std::size_t slot = hash(k);
    for (; keys_[slot] != no_key; slot = (slot + 1) & mask_)
      if (keys_[slot] == k)
        return false;
    keys_[slot] = k;
    values_[slot] = value;
    return true;
  }
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

private:
  std::size_t hash(Key k) const
  {
    // Fibonacci hashing: the high bits of the product depend on every bit of the key.
    return static_cast<std::size_t>((k * 0x9e3779b97f4a7c15ULL) >> shift_);
  }
  std::vector<Key> keys_;
  std::vector<std::uint32_t> values_;
  std::size_t mask_ = 0;
  unsigned shift_ = 60;
};

/// The coboundary of edge e, sorted.
void coboundary(const Rips_complex_2& complex, Edge_id e, std::vector<Key>& out)
{
  out.clear();
  complex.for_each_coface(e, [&](const Triangle_key& t) { out.push_back(encode(t)); });
  std::sort(out.begin(), out.end());
}

/// Sorts values[first, end) and keeps there one copy of each value of odd multiplicity (a sum
/// over Z/2).
template <class T>
void cancel_pairs(std::vector<T>& values, std::size_t first = 0)
{
  std::sort(values.begin() + first, values.end());
  std::size_t kept = first;
  for (std::size_t i = first; i < values.size();) {
    std::size_t j = i + 1;
    while (j < values.size() && values[j] == values[i])
      ++j;
    if ((j - i) % 2 == 1)
      values[kept++] = values[i];
    i = j;
  }
  values.resize(kept);
}

/// The part of a column beyond its stored head: the entries greater than `threshold` of the sum
/// of the coboundaries of some edges, regenerated on demand. `source` names the edges.
struct Tail
{
  Key threshold = no_key; // no_key: nothing beyond the head
  std::uint32_t source = 0;
};

/// The working column: a Z/2 sum of sorted runs of keys, merged lazily through a heap of run
/// heads, so that only entries up to the final pivot are ever compared. A run may end in a
/// tail, which is expanded (by the `expand` callback) when the merge reaches it.
class Working_column
{
public:
  void clear()
  {
    keys_.clear();
    heads_.clear();
  }
  /// Adds the sorted run [first, last), followed by `tail`.
  void add(const Key* first, const Key* last, Tail tail = {})
  {
    if (first == last)
      return;
    const std::size_t begin = keys_.size();
    keys_.insert(keys_.end(), first, last);
    heads_.push_back(Run{keys_[begin], begin, keys_.size(), tail});
    std::push_heap(heads_.begin(), heads_.end(), later);
  }
  /// Adds a sorted column without tail that holds `pivot`, the key just popped: the two copies
  /// cancel.
  void add_owner(const std::vector<Key>& column, Key pivot)
  {
    if (!column.empty() && column.front() == pivot) {
      add(column.data() + 1, column.data() + column.size());
    } else {
      add(column.data(), column.data() + column.size());
      add(&pivot, &pivot + 1);
    }
  }
  /// Removes and returns the oldest key of odd multiplicity, or no_key if the column is zero.
  /// expand(tail) must add the tail's entries; they are all larger than the current key.
  template <class Expand>
  Key pop_pivot(Expand expand)
  {
    while (!heads_.empty()) {
      const Key k = heads_.front().key;
      std::size_t multiplicity = 0;
      while (!heads_.empty() && heads_.front().key == k) {
        const Tail tail = advance_front();
        if (tail.threshold != no_key)
          expand(tail);
        ++multiplicity;
      }
      if (multiplicity % 2 == 1)
        return k;
    }
    return no_key;
  }
  /// After the pivot was popped: moves up to `max` more keys of odd multiplicity into `head`
  /// without expanding any tail, and returns the threshold up to which `head` is complete.
  Key take_head(std::size_t max, std::vector<Key>& head)
  {
    for (std::size_t taken = 0; taken < max && !heads_.empty();) {
      const Key k = heads_.front().key;
      std::size_t multiplicity = 0;
      bool truncated = false;
      while (!heads_.empty() && heads_.front().key == k) {
        truncated = advance_front().threshold != no_key || truncated;
        ++multiplicity;
      }
      if (multiplicity % 2 == 1) {
        head.push_back(k);
        ++taken;
      }
      if (truncated)
        return k; // the tail's entries are larger than k
    }
    return heads_.empty() ? no_key : head.back();
  }

private:
  struct Run
  {
    Key key; // keys_[next]
    std::size_t next, end;
    Tail tail;
  };
  static bool later(const Run& a, const Run& b) { return a.key > b.key; }
  /// Advances the front run; returns its tail if the run just ended.
  Tail advance_front()
  {
    std::pop_heap(heads_.begin(), heads_.end(), later);
    Run& run = heads_.back();
    if (++run.next == run.end) {
      const Tail tail = run.tail;
      heads_.pop_back();
      return tail;
    }
    run.key = keys_[run.next];
    std::push_heap(heads_.begin(), heads_.end(), later);
    return Tail{};
  }
  std::vector<Key> keys_;
  std::vector<Run> heads_;
};

/// Apparent pairs and the triangle count in one pass: every triangle is found once, from its
/// longest edge (a positive edge, see the top of the file); the smallest apex there is the
/// edge's apparent partner. Returns the triangle count; apex[e] stays no_apex if e is not the
/// longest edge of any triangle.
std::size_t find_apparent_pairs(const Rips_complex_2& complex, Execution execution,
                                std::vector<Point_id>& apex)
{
  const std::size_t n = complex.number_of_vertices();
  apex.assign(complex.number_of_edges(), no_apex);
  // A few large blocks: each owns a vertex-indexed scratch array.
  constexpr std::size_t blocks = 16;
  const std::size_t block_size = (n + blocks - 1) / blocks;
  std::vector<std::size_t> block_triangles(blocks, 0);
  internal::parallel_for(blocks, execution, [&](std::size_t b) {
    // edge_to[w] = the edge uw while vertex u is processed. Marking u's row once and scanning
    // each row v is cheaper than merging rows u and v for every edge uv.
    constexpr Edge_id unmarked = std::numeric_limits<Edge_id>::max();
    std::vector<Edge_id> edge_to(n, unmarked);
    std::size_t count = 0;
    for (std::size_t u = b * block_size; u < std::min(n, (b + 1) * block_size); ++u) {
      const Id_range<Point_id> row = complex.neighbors(static_cast<Point_id>(u));
      const Id_range<Edge_id> row_edges = complex.incident_edges(static_cast<Point_id>(u));
      for (std::size_t k = 0; k < row.size(); ++k)
        edge_to[row[k]] = row_edges[k];
      for (std::size_t k = 0; k < row.size(); ++k) {
        const Point_id v = row[k];
        if (v < u)
          continue; // edge uv is handled from its smaller endpoint: disjoint slots
        const Edge_id e = row_edges[k];
        const Id_range<Point_id> v_row = complex.neighbors(v);
        const Id_range<Edge_id> v_row_edges = complex.incident_edges(v);
        Point_id first = no_apex; // apex[e] is a cache miss away: write it once
        for (std::size_t j = 0; j < v_row.size(); ++j) {
          // w = v_row[j] closes a triangle with longest edge e iff uw and vw are older than e
          // (an unmarked w is not a neighbour of u).
          if (edge_to[v_row[j]] < e && v_row_edges[j] < e) {
            if (first == no_apex)
              first = v_row[j]; // rows are sorted: the first apex is the smallest
            ++count;
          }
        }
        if (first != no_apex)
          apex[e] = first;
      }
      for (Point_id w : row)
        edge_to[w] = unmarked;
    }
    block_triangles[b] = count;
  });
  return std::accumulate(block_triangles.begin(), block_triangles.end(), std::size_t(0));
}

/// How many entries of each reduced column are stored; the rest is regenerated when needed.
constexpr std::size_t head_length = 8;

/// Reduced columns, each stored as its head (its first entries, pivot first), the threshold up
/// to which the head is complete, and its terms: the edges whose coboundaries sum to it
/// (Ripser's reduction matrix). The rest of a column is regenerated from its terms only when a
/// reduction gets that far, which is rare. Storing whole columns took 250 MB on a 1M-point
/// plane; regenerating them on every addition, three times the time.
class Stored_columns
{
public:
  /// Appends a column of the given head [first, last), threshold and terms.
  template <class Edge_iterator>
  void push_back(const Key* first, const Key* last, Key threshold, Edge_iterator terms_first,
                 Edge_iterator terms_last)
  {
    heads_.insert(heads_.end(), first, last);
    heads_end_.push_back(heads_.size());
    thresholds_.push_back(threshold);
    terms_.insert(terms_.end(), terms_first, terms_last);
    terms_end_.push_back(terms_.size());
  }
  std::size_t size() const { return heads_end_.size(); }
  const Key* head_begin(std::size_t c) const
  {
    return heads_.data() + (c == 0 ? 0 : heads_end_[c - 1]);
  }
  const Key* head_end(std::size_t c) const { return heads_.data() + heads_end_[c]; }
  Key threshold(std::size_t c) const { return thresholds_[c]; }
  const Edge_id* terms_begin(std::size_t c) const
  {
    return terms_.data() + (c == 0 ? 0 : terms_end_[c - 1]);
  }
  const Edge_id* terms_end(std::size_t c) const { return terms_.data() + terms_end_[c]; }

private:
  std::vector<Key> heads_;
  std::vector<std::size_t> heads_end_;
  std::vector<Key> thresholds_;
  std::vector<Edge_id> terms_;
  std::vector<std::size_t> terms_end_;
};

/// Reduces one column at a time against the apparent columns and the columns stored so far,
/// which it only reads. Stops at the first pivot that no column owns.
class Column_reducer
{
public:
  Column_reducer(const Rips_complex_2& complex, const std::vector<Point_id>& apparent_apex,
                 const Pivot_table& pivots, const Stored_columns& stored)
      : complex_(complex), apparent_apex_(apparent_apex), pivots_(pivots), stored_(stored)
  {
  }

  /// Starts the column of edge e from its coboundary.
  void start(Edge_id e)
  {
    terms_.assign(1, e);
    working_.clear();
    coboundary(complex_, e, cofaces_);
    working_.add(cofaces_.data(), cofaces_.data() + cofaces_.size());
  }
  /// Starts a column again from its terms [first, last) (its edge first), whose sum has no
  /// entry below `pivot`.
  void resume(const Edge_id* first, const Edge_id* last, Key pivot)
  {
    terms_.assign(first, last);
    working_.clear();
    add_coboundaries(first, last, pivot);
  }
  /// Adds owners' columns until the pivot is nobody's. Returns false for a zero column; else the
  /// head (pivot first) and threshold are in head() and threshold().
  bool reduce()
  {
    const auto expand = [this](Tail tail) {
      add_coboundaries(stored_.terms_begin(tail.source), stored_.terms_end(tail.source),
                       tail.threshold + 1);
    };
    for (Key pivot = working_.pop_pivot(expand); pivot != no_key;
         pivot = working_.pop_pivot(expand)) {
      const Triangle_key t = decode(pivot);
      if (apparent_apex_[t.max_edge] == t.apex) {
        terms_.push_back(t.max_edge);
        coboundary(complex_, t.max_edge, cofaces_);
        working_.add_owner(cofaces_, pivot);
        continue;
      }
      const std::uint32_t owner = pivots_.find(pivot);
      if (owner == Pivot_table::none) {
        head_.assign(1, pivot);
        threshold_ = working_.take_head(head_length - 1, head_);
        return true;
      }
      terms_.insert(terms_.end(), stored_.terms_begin(owner), stored_.terms_end(owner));
      working_.add(stored_.head_begin(owner), stored_.head_end(owner),
                   Tail{stored_.threshold(owner), owner});
      working_.add(&pivot, &pivot + 1); // cancels the owner's copy of the pivot
    }
    return false;
  }
  const std::vector<Key>& head() const { return head_; }
  Key threshold() const { return threshold_; }
  /// The terms of the column, its edge first, repetitions cancelled.
  const std::vector<Edge_id>& terms()
  {
    cancel_pairs(terms_, 1);
    return terms_;
  }

private:
  /// Adds the entries from `from` on of the coboundaries of edges[first, last).
  void add_coboundaries(const Edge_id* first, const Edge_id* last, Key from)
  {
    for (const Edge_id* e = first; e != last; ++e) {
      // The rows are cache misses: request them all before the merges need them.
      const Rips_edge& edge = complex_.edges()[*e];
      prefetch(complex_.neighbors(edge.u).begin());
      prefetch(complex_.incident_edges(edge.u).begin());
      prefetch(complex_.neighbors(edge.v).begin());
      prefetch(complex_.incident_edges(edge.v).begin());
    }
    for (const Edge_id* e = first; e != last; ++e) {
      coboundary(complex_, *e, cofaces_);
      const Key* first_key = cofaces_.data();
      const Key* last_key = first_key + cofaces_.size();
      working_.add(std::lower_bound(first_key, last_key, from), last_key);
    }
  }

  const Rips_complex_2& complex_;
  const std::vector<Point_id>& apparent_apex_;
  const Pivot_table& pivots_;
  const Stored_columns& stored_;
  Working_column working_;
  std::vector<Key> cofaces_, head_;
  std::vector<Edge_id> terms_;
  Key threshold_ = no_key;
};

/// Columns reduced in parallel, for one block of a batch: heads (empty for a zero column),
/// thresholds and terms, concatenated.
struct Reduced_block
{
  std::vector<Key> heads;
  std::vector<std::size_t> heads_end;
  std::vector<Key> thresholds;
  std::vector<Edge_id> terms;
  std::vector<std::size_t> terms_end;
  void clear()
  {
    heads.clear();
    heads_end.clear();
    thresholds.clear();
    terms.clear();
    terms_end.clear();
  }
};

void reduce_optimised(const Rips_complex_2& complex, const std::vector<char>& positive,
                      Execution execution, Persistence& result)
{
  const std::size_t m = complex.number_of_edges();
  std::vector<Point_id> apparent_apex;
  result.number_of_triangles = find_apparent_pairs(complex, execution, apparent_apex);

  std::vector<Edge_id> columns; // the columns to reduce, youngest first
  for (std::size_t e = m; e-- > 0;)
    if (positive[e] && apparent_apex[e] == no_apex)
      columns.push_back(static_cast<Edge_id>(e));

  // The standard reduction, in batches of consecutive columns. First every column of a batch
  // is reduced in parallel against the apparent columns and the earlier batches' columns,
  // which are final: these are the additions the sequential reduction would make, in the same
  // order, up to the first pivot owned by nobody yet. Then, in column order, that pivot is
  // taken if no earlier column of the batch took it meanwhile, else the column is resumed
  // against all stored columns. Batch size: big enough to keep the cores busy, small enough that
  // columns of one batch rarely meet (8192 on a 1M-point plane: 6000 resumed columns out of
  // 860000).
  constexpr std::size_t block_size = 256;
  const std::size_t batch_size = std::clamp<std::size_t>(columns.size() / 64, block_size, 8192);
  Pivot_table pivots(columns.size());
  Stored_columns stored;
  std::vector<Persistence_pair> reduced_pairs; // youngest edge first
  const auto store = [&](Edge_id e, const Key* head_first, const Key* head_last, Key threshold,
                         const Edge_id* terms_first, const Edge_id* terms_last) {
    stored.push_back(head_first, head_last, threshold, terms_first, terms_last);
    reduced_pairs.push_back(Persistence_pair{e, decode(*head_first)});
  };
  std::vector<Reduced_block> blocks((batch_size + block_size - 1) / block_size);
  std::vector<Column_reducer> reducers(blocks.size(),
                                       Column_reducer(complex, apparent_apex, pivots, stored));
  Column_reducer& resumer = reducers.front();
  for (std::size_t batch = 0; batch < columns.size(); batch += batch_size) {
    const std::size_t batch_end = std::min(columns.size(), batch + batch_size);
    internal::parallel_for(
        (batch_end - batch + block_size - 1) / block_size, execution, [&](std::size_t b) {
          Reduced_block& out = blocks[b];
          Column_reducer& reducer = reducers[b];
          out.clear();
          const std::size_t first = batch + b * block_size;
          for (std::size_t i = first; i < std::min(batch_end, first + block_size); ++i) {
            reducer.start(columns[i]);
            if (reducer.reduce()) {
              out.heads.insert(out.heads.end(), reducer.head().begin(), reducer.head().end());
              out.thresholds.push_back(reducer.threshold());
              const std::vector<Edge_id>& terms = reducer.terms();
              out.terms.insert(out.terms.end(), terms.begin(), terms.end());
            } else {
              out.thresholds.push_back(no_key);
            }
            out.heads_end.push_back(out.heads.size());
            out.terms_end.push_back(out.terms.size());
          }
        });
    const auto head_of = [&](std::size_t i) {
      const Reduced_block& block = blocks[(i - batch) / block_size];
      const std::size_t k = (i - batch) % block_size;
      return std::make_pair(block.heads.data() + (k == 0 ? 0 : block.heads_end[k - 1]),
                            block.heads.data() + block.heads_end[k]);
    };
    for (std::size_t i = batch; i < batch_end; ++i) {
      // Each column's first look-up is a cache miss: ask ahead for a later column's slot.
      constexpr std::size_t lookahead = 16;
      if (i + lookahead < batch_end) {
        const auto [first, last] = head_of(i + lookahead);
        if (first != last)
          pivots.prefetch_slot(*first);
      }
      const Reduced_block& block = blocks[(i - batch) / block_size];
      const std::size_t k = (i - batch) % block_size;
      const auto [head_first, head_last] = head_of(i);
      if (head_first == head_last)
        continue; // a zero column: its edge is essential
      const Edge_id* terms_first = block.terms.data() + (k == 0 ? 0 : block.terms_end[k - 1]);
      const Edge_id* terms_last = block.terms.data() + block.terms_end[k];
      if (pivots.insert_if_absent(*head_first, static_cast<std::uint32_t>(stored.size()))) {
        store(columns[i], head_first, head_last, block.thresholds[k], terms_first, terms_last);
        continue;
      }
      resumer.resume(terms_first, terms_last, *head_first);
      if (resumer.reduce()) {
        const std::vector<Edge_id>& terms = resumer.terms();
        const std::vector<Key>& head = resumer.head();
        pivots.insert_if_absent(head.front(), static_cast<std::uint32_t>(stored.size()));
        store(columns[i], head.data(), head.data() + head.size(), resumer.threshold(), terms.data(),
              terms.data() + terms.size());
      }
    }
  }

  // Apparent and reduced pairs, merged by edge.
  result.pairs.reserve(m - result.forest_edges.size());
  auto reduced = reduced_pairs.rbegin();
  for (std::size_t e = 0; e < m; ++e) {
    if (apparent_apex[e] != no_apex)
      result.pairs.push_back(Persistence_pair{
          static_cast<Edge_id>(e), Triangle_key{static_cast<Edge_id>(e), apparent_apex[e]}});
    else if (reduced != reduced_pairs.rend() && reduced->edge == e)
      result.pairs.push_back(*reduced++);
  }
}

} // namespace

Persistence compute_persistence(const Rips_complex_2& complex, Reduction reduction,
                                Execution execution)
{
  Persistence result;
  const std::vector<char> positive = classify_edges(complex, result);
  switch (reduction) {
  case Reduction::plain:
    reduce_plain(complex, positive, result);
    break;
  case Reduction::optimised:
    reduce_optimised(complex, positive, execution, result);
    break;
  default:
    throw std::invalid_argument("compute_persistence: unknown reduction " +
                                std::to_string(static_cast<int>(reduction)));
  }
  // Pairs are sorted by edge: the unpaired positive edges fall out of one merge.
  auto pair = result.pairs.begin();
  for (std::size_t e = 0; e < positive.size(); ++e) {
    if (!positive[e])
      continue;
    if (pair != result.pairs.end() && pair->edge == e)
      ++pair;
    else
      result.essential_edges.push_back(static_cast<Edge_id>(e));
  }
  result.betti_1 = result.essential_edges.size();
  result.positive_triangles = result.number_of_triangles - result.pairs.size();
  return result;
}

} // namespace holes3d
