// "vega-util" for vega-interpreter (an ES module): the three helpers it imports, taken from the
// global `vega` that the UMD build of Vega defines earlier on the page (viz/web_assets.hpp).
export const { ascending, isString, DisallowedObjectProperties } = globalThis.vega;
