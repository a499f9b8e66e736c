//! SVG text rasterised to PNG with resvg and the system's fonts (feature
//! `png`); without the feature there are no PNGs.

#[cfg(feature = "png")]
use std::sync::{Arc, OnceLock};

/// The system fonts, loaded once; `None` if there are none.
#[cfg(feature = "png")]
fn fonts() -> Option<Arc<resvg::usvg::fontdb::Database>> {
    static DB: OnceLock<Option<Arc<resvg::usvg::fontdb::Database>>> = OnceLock::new();
    DB.get_or_init(|| {
        let mut db = resvg::usvg::fontdb::Database::new();
        db.load_system_fonts();
        let family = db
            .faces()
            .flat_map(|f| f.families.iter().map(|(n, _)| n.clone()))
            .find(|n| n == "DejaVu Sans" || n == "Liberation Sans" || n == "Arial")
            .or_else(|| {
                db.faces()
                    .next()
                    .and_then(|f| f.families.first().map(|(n, _)| n.clone()))
            })?;
        db.set_sans_serif_family(family);
        Some(Arc::new(db))
    })
    .clone()
}

/// Rasterises SVG text to PNG bytes; `None` without fonts or on failure.
#[cfg(feature = "png")]
pub(crate) fn png(svg: &str) -> Option<Vec<u8>> {
    let opt = resvg::usvg::Options {
        fontdb: fonts()?,
        ..resvg::usvg::Options::default()
    };
    let tree = resvg::usvg::Tree::from_str(svg, &opt).ok()?;
    let size = tree.size().to_int_size();
    let mut pixmap = resvg::tiny_skia::Pixmap::new(size.width(), size.height())?;
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    pixmap.encode_png().ok()
}

/// Without the `png` feature there is no rasteriser: never PNG bytes.
#[cfg(not(feature = "png"))]
pub(crate) fn png(_svg: &str) -> Option<Vec<u8>> {
    None
}
