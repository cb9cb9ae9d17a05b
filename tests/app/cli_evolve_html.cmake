# `ails evolve report --html` on a real archive (the live LLM run in docs/, with hostile text
# written into it), then the page in headless Chromium: it loads with no console message (the
# page has no script, and its Content-Security-Policy would log any blocked script or load),
# and its screenshot shows the convergence plot. Skipped, saying so, when there is no Chromium.
set(archive ${WORK}/html-report.sqlite)
set(html ${WORK}/html-report.html)
set(png ${WORK}/html-report.png)
set(profile ${WORK}/html-report-chromium)
file(REMOVE ${archive} ${archive}-wal ${archive}-shm ${html} ${png})
file(REMOVE_RECURSE ${profile})
file(COPY_FILE ${ARCHIVE} ${archive})

find_program(SQLITE3 sqlite3)
if(NOT SQLITE3)
  message(FATAL_ERROR "sqlite3 (scripts/install-deps.sh) is needed to write the hostile text")
endif()
set(hostile "</pre></details><script>console.error(1)</script><img src=x onerror=console.error(2)>")
execute_process(COMMAND ${SQLITE3} ${archive}
                        "UPDATE candidates SET description = '${hostile}', source = source || '// ${hostile}' WHERE id = 12"
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "sqlite3 could not write the hostile text: ${err}")
endif()

execute_process(COMMAND ${AILS} evolve report ${archive} --html ${html} RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "HTML report: ")
  message(FATAL_ERROR "evolve report --html exited ${rc}: ${out} ${err}")
endif()
file(READ ${html} page)
foreach(part "<svg" "best evaluated so far" "class='lineage'" "<h2 id=\"population\">" "<h3>Operators</h3>"
        "<h3>Answers per operator</h3>" "<pre class=\"diff\">" "&lt;script&gt;console.error\\(1\\)")
  if(NOT page MATCHES "${part}")
    message(FATAL_ERROR "the HTML report lacks '${part}'")
  endif()
endforeach()
if(page MATCHES "<script" OR page MATCHES "<img")
  message(FATAL_ERROR "the archive's text reached the page unescaped")
endif()

execute_process(COMMAND ${AILS} evolve report ${archive} --html ${WORK}/no-such-folder/r.html
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no-such-folder/r.html: cannot open for writing")
  message(FATAL_ERROR "an unwritable --html path: expected exit 2 naming it, got ${rc}: ${err}")
endif()

find_program(CHROMIUM NAMES chromium chromium-browser)
if(NOT CHROMIUM)
  message("SKIPPED: no chromium to render the HTML report in (scripts/install-deps.sh installs it)")
  return()
endif()
# Root needs --no-sandbox; a profile of its own, so that parallel tests do not share one.
set(chromium ${CHROMIUM} --headless --no-sandbox --disable-gpu --no-first-run --disable-extensions
             --disable-background-networking --user-data-dir=${profile})
execute_process(COMMAND ${chromium} --enable-logging=stderr --v=0 --window-size=1400,2000 --screenshot=${png}
                        file://${html}
                TIMEOUT 120 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${png})
  message(FATAL_ERROR "chromium could not take the screenshot (exit ${rc}): ${err}")
endif()
string(REGEX MATCHALL "[^\n]*:CONSOLE[^\n]*" console "${err}")
if(console)
  message(FATAL_ERROR "the page logged to the console:\n${console}")
endif()
file(READ ${png} size HEX OFFSET 16 LIMIT 8)
if(NOT size STREQUAL "00000578000007d0")
  message(FATAL_ERROR "the screenshot is not 1400 x 2000 pixels: IHDR ${size}")
endif()

# Chromium reads the screenshot's pixels itself: a page of the test's own decodes the PNG from
# a data URL (not tainted, unlike a file:// image). The evolution plot is the first picture
# under the summary: in the top 900 rows it finds the plot's x axis, the lowest of the longest
# runs of dark pixels in a row (the frame's top edge is as long; text, links and table borders
# make no run that long), and counts the coloured pixels (not grey, not the links' blue) the
# markers draw in the 400 rows above it.
file(READ ${png} hex HEX)
file(WRITE ${WORK}/html-report-probe.html "<!DOCTYPE html><html><body><pre id='out'>pending</pre><script>
const hex = '${hex}';
let bin = '';
for (let i = 0; i < hex.length; i += 2) bin += String.fromCharCode(parseInt(hex.substr(i, 2), 16));
const img = document.createElement('img');
img.src = 'data:image/png;base64,' + btoa(bin);
document.body.appendChild(img);
window.addEventListener('load', () => {
  const w = img.naturalWidth, canvas = document.createElement('canvas');
  canvas.width = w, canvas.height = img.naturalHeight;
  const g = canvas.getContext('2d');
  g.drawImage(img, 0, 0);
  const d = g.getImageData(0, 0, w, canvas.height).data;
  const at = (x, y) => d.subarray(4 * (y * w + x), 4 * (y * w + x) + 3);
  const dark = (x, y) => Math.max(...at(x, y)) < 190;
  let axis = {length: 0, y: 0, from: 0};
  for (let y = 0; y < 900; ++y)
    for (let x = 0, run = 0; x < w; ++x) {
      run = dark(x, y) ? run + 1 : 0;
      if (run >= axis.length && run > 0) axis = {length: run, y: y, from: x - run + 1};
    }
  let coloured = 0;
  for (let y = Math.max(0, axis.y - 400); y < axis.y; ++y)
    for (let x = axis.from; x < axis.from + axis.length; ++x) {
      const [r, gr, b] = at(x, y);
      const linkBlue = b > r + 60 && b > gr + 60 && Math.abs(r - gr) < 40;
      if (Math.max(r, gr, b) - Math.min(r, gr, b) > 60 && !linkBlue) ++coloured;
    }
  document.getElementById('out').textContent = 'axis ' + axis.length + ' at row ' + axis.y + ', coloured ' + coloured;
});
</script></body></html>
")
execute_process(COMMAND ${chromium} --dump-dom file://${WORK}/html-report-probe.html TIMEOUT 120
                RESULT_VARIABLE rc OUTPUT_VARIABLE dom ERROR_VARIABLE err)
if(NOT dom MATCHES "axis ([0-9]+) at row ([0-9]+), coloured ([0-9]+)")
  message(FATAL_ERROR "the pixel count did not run (exit ${rc}): ${err}")
endif()
set(probe "x axis of ${CMAKE_MATCH_1} pixels at row ${CMAKE_MATCH_2}, ${CMAKE_MATCH_3} coloured pixels above it")
if(CMAKE_MATCH_1 LESS 300 OR CMAKE_MATCH_3 LESS 300)
  message(FATAL_ERROR "the screenshot shows no evolution plot: ${probe}")
endif()
message("screenshot: ${probe}")
file(REMOVE_RECURSE ${profile})
