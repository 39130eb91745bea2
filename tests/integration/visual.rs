//! The run page, the live view and `jamb tree --svg`, from the command line,
//! checked in a real headless browser when Debian's chromium is installed.

use std::io::{BufRead, BufReader, Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const JAMB: &str = env!("CARGO_BIN_EXE_jamb");

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("jamb-visual-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the door tree with mocks (a missed grasp and a slip recovered) and
/// writes its trace and page.
fn mocked_run(dir: &Path) -> (PathBuf, usize) {
    let trace = dir.join("run.jsonl");
    let status = Command::new(JAMB)
        .current_dir(root())
        .args(["run", "trees/open_door.yaml", "--quiet", "--trace"])
        .arg(&trace)
        .args([
            "--mock",
            "RecallDoor=failure:UnknownDoor",
            "--mock",
            "LookAt=success",
            "--mock",
            "DetectDoor=success",
            "--mock",
            "EstimateGrasp=success",
            "--mock",
            "ReachIK=running:2:success",
            "--mock",
            "Grasp=failure:GraspMissed,success",
            "--mock",
            "Unlatch=success",
            "--mock",
            "IsHolding=success,success,failure,success",
            "--mock",
            "OpenWithTSR=success,failure:GripperSlipped,success",
            "--mock",
            "UpdateModel=success",
            "--mock",
            "IsDoorOpen=failure,failure,failure,failure,success",
            "--mock",
            "Release=success",
            "--mock",
            "Retreat=success",
            "--mock",
            "RecordSemanticMap=success",
            "--mock",
            "FeelCloser=success",
        ])
        .status()
        .unwrap();
    assert!(status.success());
    let header = std::fs::read_to_string(&trace).unwrap();
    let first: serde_json::Value = serde_json::from_str(header.lines().next().unwrap()).unwrap();
    let nodes = first["tree"].as_array().unwrap().len();
    let page = dir.join("run.html");
    let status = Command::new(JAMB)
        .args(["show"])
        .arg(&trace)
        .arg("--out")
        .arg(&page)
        .status()
        .unwrap();
    assert!(status.success());
    (page, nodes)
}

#[test]
fn the_page_has_one_element_per_node_and_a_timeline() {
    let dir = scratch("page");
    let (page, nodes) = mocked_run(&dir);
    let html = std::fs::read_to_string(&page).unwrap();
    assert_eq!(html.matches("<g class=\"node ").count(), nodes);
    assert!(html.contains("status-failure"), "a failed leaf is coloured");
    assert!(html.contains("GripperSlipped"), "failure reasons are shown");
    assert!(
        html.contains("class=\"bar bar-halted\"")
            || html.contains("class=\"bar bar-running\"")
            || html.contains("bar-success")
    );
    assert!(!html.contains("src=\"http"), "the page is self-contained");
}

fn chromium() -> Option<&'static str> {
    ["/usr/bin/chromium", "/usr/bin/chromium-browser"]
        .into_iter()
        .find(|p| Path::new(p).exists())
}

const BROWSER_FLAGS: [&str; 10] = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--hide-scrollbars",
    "--virtual-time-budget=3000",
];

#[test]
fn a_real_browser_renders_every_node() {
    let Some(browser) = chromium() else {
        eprintln!("skipped: chromium is not installed (apt-get install chromium)");
        return;
    };
    let dir = scratch("browser");
    let (page, nodes) = mocked_run(&dir);
    let profile = dir.join("profile");
    let url = format!("file://{}", page.display());
    let dom = Command::new(browser)
        .args(BROWSER_FLAGS)
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg("--dump-dom")
        .arg(&url)
        .output()
        .unwrap();
    let dom = String::from_utf8_lossy(&dom.stdout);
    assert!(
        dom.contains(&format!("data-ready=\"{nodes}\"")),
        "the page script counted {nodes} nodes: {}",
        &dom[..dom.len().min(300)]
    );
    let shot = dir.join("run.png");
    let status = Command::new(browser)
        .args(BROWSER_FLAGS)
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--screenshot={}", shot.display()))
        .arg("--window-size=1600,1000")
        .arg(&url)
        .output()
        .unwrap();
    assert!(status.status.success());
    let png = std::fs::read(&shot).unwrap();
    assert!(
        png.starts_with(b"\x89PNG") && png.len() > 10_000,
        "a real screenshot ({} bytes)",
        png.len()
    );
    if let Ok(keep) = std::env::var("JAMB_KEEP_SCREENSHOT") {
        std::fs::copy(&shot, keep).unwrap();
    }
}

/// Opens `url` in the headless browser and gives back the DOM after its scripts ran.
fn dump_dom(browser: &str, dir: &Path, url: &str) -> String {
    let out = Command::new(browser)
        .args(BROWSER_FLAGS)
        .arg(format!("--user-data-dir={}", dir.join("profile").display()))
        .arg("--window-size=1200,1000")
        .arg("--dump-dom")
        .arg(url)
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The text of `<pre id="result">` in a dumped DOM.
fn result_json(dom: &str) -> serde_json::Value {
    let start = dom
        .find("<pre id=\"result\">")
        .unwrap_or_else(|| panic!("no result in {}", &dom[..dom.len().min(300)]));
    let text = &dom[start + "<pre id=\"result\">".len()..];
    let text = &text[..text.find("</pre>").unwrap()];
    let text = text
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"")
        .replace("&amp;", "&");
    serde_json::from_str(&text).unwrap()
}

/// What the browser drew of an SVG file opened on its own: every text with
/// its contrast against what is painted behind it (see svg_probe.js).
fn drawn_svg(browser: &str, dir: &Path, svg: &Path) -> serde_json::Value {
    let page = dir.join("probe.html");
    let svg = std::fs::read_to_string(svg).unwrap();
    std::fs::write(
        &page,
        format!(
            "<!DOCTYPE html><html><head><meta charset=\"utf-8\"></head><body style=\"margin:0\">\n{svg}\n<script>{}</script></body></html>\n",
            include_str!("svg_probe.js")
        ),
    )
    .unwrap();
    result_json(&dump_dom(
        browser,
        dir,
        &format!("file://{}", page.display()),
    ))
}

#[test]
fn the_tree_svg_opened_alone_in_a_browser_shows_coloured_readable_labels() {
    let Some(browser) = chromium() else {
        eprintln!("skipped: chromium is not installed (apt-get install chromium)");
        return;
    };
    let dir = scratch("svg");
    let svg = dir.join("tree.svg");
    let status = Command::new(JAMB)
        .current_dir(&dir)
        .args(["tree"])
        .arg(root().join("trees/open_door.yaml"))
        .args(["--svg", "--out"])
        .arg(&svg)
        .status()
        .unwrap();
    assert!(status.success());
    let drawn = drawn_svg(browser, &dir, &svg);
    let texts: Vec<&serde_json::Value> = drawn["texts"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|t| t["text"].as_str().is_some_and(|t| !t.is_empty()))
        .collect();
    for t in &texts {
        assert!(
            t["contrast"].as_f64().unwrap() >= 4.5,
            "legible against what is behind it: {t}"
        );
        assert!(t["height"].as_f64().unwrap() >= 8.0, "not too small: {t}");
        assert_eq!(t["inside"], true, "stays inside its box: {t}");
    }
    let shown: Vec<&str> = texts.iter().filter_map(|t| t["text"].as_str()).collect();
    for label in [
        "OpenDoor — main tree",
        "→ GraspHandle",
        "RecallDoor",
        "Unlatch",
        "IsHolding",
        "hold: {hold}, opens: {opens}, turn: {turn}, trajectory: {trajectory}",
    ] {
        assert!(shown.contains(&label), "{label} is drawn: {shown:?}");
    }
    let paints: std::collections::BTreeSet<&str> =
        texts.iter().filter_map(|t| t["behind"].as_str()).collect();
    assert!(
        paints.len() >= 6,
        "boxes coloured by role, on a white ground: {paints:?}"
    );
    let (w, h) = (
        drawn["width"].as_f64().unwrap(),
        drawn["height"].as_f64().unwrap(),
    );
    assert!(w <= 2000.0 && h <= 4000.0, "drawn {w} x {h} px");
}

#[test]
fn a_click_folds_a_subtree_on_the_page() {
    let Some(browser) = chromium() else {
        eprintln!("skipped: chromium is not installed (apt-get install chromium)");
        return;
    };
    let dir = scratch("fold");
    let (page, _) = mocked_run(&dir);
    let html = std::fs::read_to_string(&page).unwrap();
    // What a user does: click the first subtree's box, note, click it again.
    let clicks = r#"<script>
window.addEventListener('load', () => {
  const svg = document.querySelector('svg.tree');
  const visible = () => [...svg.querySelectorAll('g.node')].filter((g) => g.style.display !== 'none').length;
  const g = svg.querySelector('g.node.role-subtree[data-children]');
  const click = () => g.dispatchEvent(new MouseEvent('click', { bubbles: true }));
  const open = [visible(), Number(svg.getAttribute('height'))];
  click();
  const folded = [visible(), Number(svg.getAttribute('height'))];
  click();
  const reopened = [visible(), Number(svg.getAttribute('height'))];
  const pre = document.createElement('pre');
  pre.id = 'result';
  pre.textContent = JSON.stringify({ children: Number(g.dataset.children), open, folded, reopened });
  document.body.appendChild(pre);
});
</script></body>"#;
    let probe = dir.join("fold.html");
    std::fs::write(&probe, html.replace("</body>", clicks)).unwrap();
    let r = result_json(&dump_dom(
        browser,
        &dir,
        &format!("file://{}", probe.display()),
    ));
    let children = r["children"].as_u64().unwrap();
    let count = |k: &str| r[k][0].as_u64().unwrap();
    let height = |k: &str| r[k][1].as_f64().unwrap();
    assert!(children > 0, "{r}");
    assert_eq!(count("folded"), count("open") - children, "{r}");
    assert!(
        height("folded") < height("open"),
        "the rows below move up: {r}"
    );
    assert_eq!(count("reopened"), count("open"), "{r}");
    assert_eq!(height("reopened"), height("open"), "{r}");
}

#[test]
fn the_live_view_streams_events_while_the_tree_runs() {
    let dir = scratch("live");
    let tree = dir.join("slow.yaml");
    std::fs::write(&tree, "trees:\n  Slow:\n    root:\n      Sequence:\n        - Sleep: { msec: 1500 }\n        - AlwaysSuccess\n").unwrap();
    let mut child = Command::new(JAMB)
        .args(["run"])
        .arg(&tree)
        .args([
            "--quiet",
            "--live",
            "--live-port",
            "0",
            "--live-linger",
            "1",
        ])
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let mut stderr = BufReader::new(child.stderr.take().unwrap());
    let mut line = String::new();
    stderr.read_line(&mut line).unwrap();
    let addr = line
        .trim()
        .strip_prefix("live view: http://")
        .and_then(|a| a.strip_suffix('/'))
        .unwrap_or_else(|| panic!("unexpected: {line}"))
        .to_string();

    let mut page = std::net::TcpStream::connect(&addr).unwrap();
    page.write_all(b"GET / HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n")
        .unwrap();
    let mut body = String::new();
    page.read_to_string(&mut body).unwrap();
    assert!(
        body.contains("window.LIVE_URL"),
        "the live page follows the event stream"
    );
    assert!(body.contains("<g class=\"node "));

    let mut events = std::net::TcpStream::connect(&addr).unwrap();
    events
        .set_read_timeout(Some(Duration::from_secs(5)))
        .unwrap();
    events
        .write_all(b"GET /events HTTP/1.1\r\nHost: localhost\r\n\r\n")
        .unwrap();
    let mut reader = BufReader::new(events);
    let deadline = Instant::now() + Duration::from_secs(8);
    let mut seen = String::new();
    while Instant::now() < deadline && !seen.contains("\"to\":\"success\"") {
        let mut l = String::new();
        if reader.read_line(&mut l).unwrap_or(0) == 0 {
            break;
        }
        seen.push_str(&l);
    }
    assert!(seen.contains("text/event-stream"), "{seen}");
    assert!(
        seen.contains("data: {") && seen.contains("\"to\":\"success\""),
        "an event arrived while running: {seen}"
    );
    let status = child.wait().unwrap();
    assert!(status.success());
}
