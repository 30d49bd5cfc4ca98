// poinsot HTML viewer (io/html_viewer.h), run first: every script error, unhandled promise
// rejection and console.error of the page is counted on <body> (data-errors) and its text kept
// in #errors, so that a reader and the browser test see them (tests/viewer/).
(function () {
  'use strict';
  var count = 0;
  function record(text) {
    ++count;
    document.body.dataset.errors = String(count);
    var list = document.getElementById('errors');
    if (list) {
      list.hidden = false;
      list.appendChild(document.createElement('li')).textContent = String(text);
    }
  }
  window.addEventListener('error', function (event) { record(event.message || 'script error'); });
  window.addEventListener('unhandledrejection', function (event) { record('unhandled rejection: ' + event.reason); });
  var original = console.error;
  console.error = function () {
    record(Array.prototype.join.call(arguments, ' '));
    return original.apply(console, arguments);
  };
  document.body.dataset.errors = '0';
})();
