// The synthesis library's sources arrive with the synthesis issue; this file keeps the target
// buildable until then and is removed by it.
