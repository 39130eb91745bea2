//! The detector runtime end to end through tract on a tiny ONNX graph with the YOLOv8/YOLO11
//! output layout (tests/fixtures/tiny_yolo.onnx, built by models/tools/make_tiny_yolo_fixture.py):
//! 8×8 anchors on a 64×64 input, 24×24 boxes, class scores from the cell colour; and the
//! shipped model (models/door_detector.onnx) on a simulator frame of the default world.

use std::path::PathBuf;

use image::{Rgb, RgbImage};
use jamb::backends::sim::label_boxes::{label_boxes, panel_class, HANDLE_CLASS_ID};
use jamb::backends::sim::{SimBackend, WorldSpec};
use jamb::perception::detection::BoundingBox;
use jamb::perception::letterbox::{letterbox_into, Letterbox};
use jamb::perception::model_card::ModelCard;
use jamb::perception::nms::non_max_suppression;
use jamb::perception::yolo_decode::decode_yolo;
use jamb::perception::{Detection, Detector};

fn fixture() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/tiny_yolo.onnx"
    ))
}

fn image_with_patch(w: u32, h: u32, patch: (u32, u32, u32, u32), color: [u8; 3]) -> RgbImage {
    RgbImage::from_fn(w, h, |x, y| {
        if x >= patch.0 && x < patch.2 && y >= patch.1 && y < patch.3 {
            Rgb(color)
        } else {
            Rgb([255, 255, 255])
        }
    })
}

#[test]
fn loads_the_card_and_input_size() {
    let det = Detector::load(&fixture()).unwrap();
    assert_eq!(
        det.classes(),
        ["door", "handle", "cabinet door", "refrigerator door"]
    );
    assert_eq!(det.input_size(), (64, 64));
    assert_eq!(det.score_threshold, 0.5);
}

#[test]
fn detects_a_patch_through_the_letterbox() {
    let det = Detector::load(&fixture()).unwrap();
    // 128×64 → scale 0.5, 64×32 on the 64×64 input, 16 px grey bars top and bottom.
    // The red patch x ∈ [32, 64), y ∈ [16, 48) lands on input cells cols 2–3, rows 3–4.
    let img = image_with_patch(128, 64, (32, 16, 64, 48), [255, 0, 0]);
    let found = det.detect(&img).unwrap();
    assert!(!found.is_empty());
    assert!(found.iter().all(|d| d.class == "door" && d.class_id == 0));
    assert!(found.windows(2).all(|w| w[0].score >= w[1].score));
    // Every box is a 24 px input box = 48 px in the original, centred on a patch cell:
    // input centres x ∈ {20, 28}, y ∈ {28, 36} → original x ∈ {40, 56}, y ∈ {24, 40}.
    for d in &found {
        let (cx, _) = d.bbox.center();
        assert!((d.bbox.width() - 48.0).abs() < 1e-3, "{:?}", d.bbox);
        assert!(
            [40.0, 56.0].iter().any(|x| (cx - x).abs() < 1e-3),
            "{:?}",
            d.bbox
        );
        assert!(d.bbox.y1 >= 0.0 && d.bbox.y2 <= 64.0);
        assert!(d.score > 0.99);
    }
    // Neighbouring cells overlap with IoU 0.5 > 0.45: NMS keeps at most the two diagonal ones.
    assert!(found.len() <= 2, "{found:?}");
    for (i, a) in found.iter().enumerate() {
        for b in &found[i + 1..] {
            assert!(a.bbox.iou(&b.bbox) <= 0.45);
        }
    }
}

#[test]
fn class_follows_the_colour_and_blank_images_give_nothing() {
    let det = Detector::load(&fixture()).unwrap();
    let green = image_with_patch(64, 64, (0, 0, 16, 16), [0, 255, 0]);
    let found = det.detect(&green).unwrap();
    assert!(!found.is_empty());
    assert!(found.iter().all(|d| d.class == "handle"));
    let blank = image_with_patch(50, 80, (0, 0, 0, 0), [0, 0, 0]);
    assert!(det.detect(&blank).unwrap().is_empty());
    assert!(det.detect(&RgbImage::new(0, 0)).is_err());
}

#[test]
fn missing_model_or_card_is_an_error() {
    assert!(Detector::load(&PathBuf::from("/nonexistent/model.onnx")).is_err());
    let card = ModelCard::parse("classes: [a]\n", "c").unwrap();
    assert!(Detector::load_with_card(&PathBuf::from("/nonexistent/model.onnx"), card).is_err());
    assert!(ModelCard::parse("classes: []\n", "c").is_err());
    // The fixture has 4 classes; a card with 2 does not match its output.
    let det = Detector::load_with_card(
        &fixture(),
        ModelCard::parse("classes: [a, b]\n", "c").unwrap(),
    )
    .unwrap();
    assert!(det.detect(&RgbImage::new(64, 64)).is_err());
}

#[test]
fn letterbox_places_and_maps_back() {
    let lb = Letterbox::fit(640, 480, 320, 320);
    assert_eq!((lb.scale, lb.pad_x, lb.pad_y), (0.5, 0.0, 40.0));
    assert_eq!(lb.to_original(160.0, 200.0), (320.0, 320.0));
    let img = image_with_patch(4, 2, (0, 0, 4, 2), [255, 0, 0]);
    let mut t = Vec::new();
    letterbox_into(&img, 4, 4, &mut t);
    assert_eq!(t.len(), 48);
    assert!((t[0] - 114.0 / 255.0).abs() < 1e-6, "top row is padding");
    assert_eq!(
        (t[4], t[16 + 4], t[32 + 4]),
        (1.0, 0.0, 0.0),
        "row 1 is the image, planar RGB"
    );
}

#[test]
fn decode_reads_both_layouts() {
    let classes: Vec<String> = ["a", "b"].iter().map(|s| s.to_string()).collect();
    let lb = Letterbox {
        scale: 2.0,
        pad_x: 0.0,
        pad_y: 10.0,
    };
    // Two anchors: anchor 0 = box (20, 30, 10, 10) class b 0.9; anchor 1 = low scores.
    let channels_first = [
        20.0, 5.0, 30.0, 5.0, 10.0, 1.0, 10.0, 1.0, 0.1, 0.2, 0.9, 0.1,
    ];
    let anchors_first = [
        20.0, 30.0, 10.0, 10.0, 0.1, 0.9, 5.0, 5.0, 1.0, 1.0, 0.2, 0.1,
    ];
    for (data, shape) in [(&channels_first, [1, 6, 2]), (&anchors_first, [1, 2, 6])] {
        let out = decode_yolo(data, &shape, &classes, &lb, 0.5, 100.0, 100.0).unwrap();
        assert_eq!(out.len(), 1);
        assert_eq!((out[0].class_id, out[0].class.as_str()), (1, "b"));
        assert!((out[0].score - 0.9).abs() < 1e-6);
        assert_eq!(
            out[0].bbox,
            BoundingBox {
                x1: 7.5,
                y1: 7.5,
                x2: 12.5,
                y2: 12.5
            }
        );
    }
    assert!(decode_yolo(
        &channels_first,
        &[1, 7, 2],
        &classes,
        &lb,
        0.5,
        100.0,
        100.0
    )
    .is_err());
}

#[test]
fn nms_is_per_class() {
    let b = |x: f64| BoundingBox {
        x1: x,
        y1: 0.0,
        x2: x + 10.0,
        y2: 10.0,
    };
    let d = |c: usize, s: f64, x: f64| Detection {
        class_id: c,
        class: String::new(),
        score: s,
        bbox: b(x),
    };
    let kept = non_max_suppression(
        vec![
            d(0, 0.5, 1.0),
            d(0, 0.9, 0.0),
            d(1, 0.8, 0.0),
            d(0, 0.7, 30.0),
        ],
        0.45,
        10,
    );
    let got: Vec<(usize, f64)> = kept.iter().map(|k| (k.class_id, k.score)).collect();
    assert_eq!(got, vec![(0, 0.9), (1, 0.8), (0, 0.7)]);
    assert_eq!(
        non_max_suppression(vec![d(0, 0.9, 0.0), d(0, 0.8, 50.0)], 0.45, 1).len(),
        1
    );
}

/// What the door-opening skills rely on: the robot starts in front of the room door of the
/// default world; with the head pointed at the door, the shipped model finds the door and its
/// handle, each with IoU > 0.5 against the simulator's ground-truth boxes.
#[test]
fn shipped_model_finds_the_room_door_and_its_handle_in_the_sim() {
    let model = PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/door_detector.onnx"
    ));
    let detector = Detector::load(&model).unwrap();
    let sim = SimBackend::default_home().unwrap();
    let robot = sim.robot();
    let frame = futures::executor::block_on(async {
        robot.camera.point_head(0.0, -0.2).await.unwrap();
        robot.camera.capture().await.unwrap()
    });
    let image = jamb::perception::cloud::colour_image(&frame.cloud).unwrap();
    let (w, h) = image.dimensions();

    let spec = WorldSpec::default_world();
    let classes: Vec<usize> = spec.doors.iter().map(panel_class).collect();
    let room = spec
        .doors
        .iter()
        .position(|d| d.name == "room_door")
        .unwrap();
    let truth = label_boxes(
        &sim.ground_truth().render_labelled(false, 0).labels,
        w,
        h,
        &classes,
    );
    let truth_box = |class_id: usize| {
        let b = truth
            .iter()
            .find(|b| b.door == room && b.class_id == class_id)
            .unwrap_or_else(|| panic!("class {class_id} not in view: {truth:?}"));
        BoundingBox {
            x1: b.x1 as f64,
            y1: b.y1 as f64,
            x2: b.x2 as f64,
            y2: b.y2 as f64,
        }
    };

    let found = detector.detect(&image).unwrap();
    for (class, truth) in [
        ("door", truth_box(0)),
        ("handle", truth_box(HANDLE_CLASS_ID)),
    ] {
        let best = found
            .iter()
            .filter(|d| d.class == class)
            .map(|d| d.bbox.iou(&truth))
            .fold(0.0, f64::max);
        assert!(
            best > 0.5,
            "{class}: best IoU {best:.2} with {truth:?}; detections {found:?}"
        );
    }
}
