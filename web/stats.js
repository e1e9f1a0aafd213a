// The figures of a plan shown under the outcome, from the plan's stats: Planner 2's manipulation
// graph and Planner 3's randomized potential field search. Rows are [label, value] texts; a stat
// the plan does not carry has no row.

const count = (x) => Math.round(x).toLocaleString('en-US');
const ms = (x) => `${count(x)} ms`;
const hasAll = (stats, keys) => keys.every((k) => typeof stats?.[k] === 'number');

/** Planner 2's figures of its manipulation graph. */
export function graphFigures(stats) {
  const has = (...keys) => hasAll(stats, keys);
  const rows = [];
  if (has('components_p01', 'components_p10')) {
    rows.push(['C_grasp components, pairing [0, 1]', count(stats.components_p01)]);
    rows.push(['C_grasp components, pairing [1, 0]', count(stats.components_p10)]);
  }
  if (has('nodes_reached')) rows.push(['nodes reached', count(stats.nodes_reached)]);
  if (has('links')) rows.push(['links found', count(stats.links)]);
  if (has('jump_points_tried', 'jump_points')) {
    rows.push(['jump points tried', `${count(stats.jump_points_tried)} of ${count(stats.jump_points)}`]);
  }
  if (has('transit_searches')) rows.push(['transit searches', count(stats.transit_searches)]);
  if (has('components_used')) rows.push(['components on the path', count(stats.components_used)]);
  for (const [key, label] of [['grid_ms', 'C_grasp grid'], ['components_ms', 'components'],
    ['graph_ms', 'graph search'], ['transfer_ms', 'transfer paths'], ['check_ms', 'check']]) {
    if (has(key)) rows.push([`time: ${label}`, ms(stats[key])]);
  }
  return rows;
}

// Planner 3's counts (core/include/dualarm/planner3.h), in the order of its search.
export const searchCounts = Object.freeze([
  ['minima', 'local minima'],
  ['down_steps', 'down steps'],
  ['random_walks', 'random walks'],
  ['backtracks', 'backtracks'],
  ['transits_one_arm', 'one-arm transits kept'],
  ['transits_two_arm', 'two-arm transits kept'],
  ['transit_attempts', 'transit attempts'],
  ['transit_failures', 'transits failed'],
  ['transit_no_goal', 'transits without a goal region'],
  ['transit_no_obstacle', 'one-arm transits without an obstacle'],
  ['transit_fallbacks', 'transits of the other kind tried'],
]);
export const searchTimes = Object.freeze([
  ['potential_ms', 'potential'], ['search_ms', 'search'], ['smoothing_ms', 'smoothing'],
  ['check_ms', 'check'],
]);

/** Planner 3's figures of its search: minima, escapes, walks, transits, smoothing, phase times. */
export function searchFigures(stats) {
  const has = (...keys) => hasAll(stats, keys);
  const rows = [];
  const [minima, ...rest] = searchCounts;
  if (has(minima[0])) rows.push([minima[1], count(stats[minima[0]])]);
  if (has('escapes_won', 'escapes_tried')) {
    rows.push(['escapes won', `${count(stats.escapes_won)} of ${count(stats.escapes_tried)}`]);
  } else if (has('escapes_tried')) {
    rows.push(['escapes tried', count(stats.escapes_tried)]);
  }
  for (const [key, label] of rest) if (has(key)) rows.push([label, count(stats[key])]);
  if (has('smoothing_gain')) {
    rows.push(['joint travel removed by smoothing', `${(100 * stats.smoothing_gain).toFixed(1)} %`]);
  }
  for (const [key, label] of searchTimes) if (has(key)) rows.push([`time: ${label}`, ms(stats[key])]);
  return rows;
}

/** The figures of a plan document: {caption, rows}, no rows for a planner without figures. */
export function planFigures(plan) {
  if (plan?.planner === 'planner2') return { caption: 'manipulation graph', rows: graphFigures(plan.stats) };
  if (plan?.planner === 'planner3') {
    return { caption: 'randomized potential field search', rows: searchFigures(plan.stats) };
  }
  return { caption: '', rows: [] };
}
