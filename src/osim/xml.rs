//! A small element tree written with quick-xml (its escaping), for the OpenSim documents.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use quick_xml::Writer;

/// One XML element: name, attributes, text or children.
#[derive(Clone, Debug, PartialEq)]
pub struct El {
    /// Tag name.
    pub name: String,
    /// Attributes in order.
    pub attrs: Vec<(String, String)>,
    /// Text content (written before the children; an element has one or the other).
    pub text: Option<String>,
    /// Child elements.
    pub kids: Vec<El>,
}

impl El {
    /// An empty element `name`.
    pub fn new(name: &str) -> El {
        El {
            name: name.into(),
            attrs: Vec::new(),
            text: None,
            kids: Vec::new(),
        }
    }

    /// Element `name` with attribute `name="object_name"` (the OpenSim object's name).
    pub fn named(tag: &str, object_name: &str) -> El {
        El::new(tag).attr("name", object_name)
    }

    /// Element `name` holding `text`.
    pub fn text(name: &str, text: impl Into<String>) -> El {
        let mut e = El::new(name);
        e.text = Some(text.into());
        e
    }

    /// With attribute `k="v"`.
    pub fn attr(mut self, k: &str, v: &str) -> El {
        self.attrs.push((k.into(), v.into()));
        self
    }

    /// With child `kid`.
    pub fn kid(mut self, kid: El) -> El {
        self.kids.push(kid);
        self
    }

    /// With children `kids`.
    pub fn kids(mut self, kids: impl IntoIterator<Item = El>) -> El {
        self.kids.extend(kids);
        self
    }

    /// Write this element (and its children) to `w`.
    pub fn write<W: std::io::Write>(&self, w: &mut Writer<W>) -> std::io::Result<()> {
        let mut start = BytesStart::new(self.name.as_str());
        for (k, v) in &self.attrs {
            start.push_attribute((k.as_str(), v.as_str()));
        }
        if self.text.is_none() && self.kids.is_empty() {
            return w.write_event(Event::Empty(start));
        }
        w.write_event(Event::Start(start))?;
        if let Some(t) = &self.text {
            w.write_event(Event::Text(BytesText::new(t)))?;
        }
        for k in &self.kids {
            k.write(w)?;
        }
        w.write_event(Event::End(BytesEnd::new(self.name.as_str())))
    }
}

/// The document text of `root` with an XML declaration, tab-indented as OpenSim writes.
pub fn document(root: &El) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b'\t', 1);
    // Writing to a Vec cannot fail.
    let _ = w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
    let _ = root.write(&mut w);
    let mut s = String::from_utf8(w.into_inner()).unwrap_or_default();
    s.push('\n');
    s
}

/// A number as OpenSim reads it: Rust's shortest round-trip decimal form.
pub fn num(v: f64) -> String {
    format!("{v}")
}

/// Three numbers separated by spaces (an OpenSim Vec3).
pub fn vec3(v: [f64; 3]) -> String {
    format!("{} {} {}", num(v[0]), num(v[1]), num(v[2]))
}
