//! Issue 10: `/saen/contacts` and `/saen/operator` written and read back.

use saen_record::{ContactSample, OperatorEvent, Record, RecordConfig, RunRecorder, schema};

use crate::synthetic::Synthetic;

#[test]
fn contacts_and_operator_actions_read_back_and_an_end_of_contact_is_written_once() {
    let dir = crate::tmp();
    let path = dir.path().join("contacts.mcap");
    let run = Synthetic::new(0);
    let mut rec = RunRecorder::create(&path, &run.info, RecordConfig::default()).unwrap();
    let on_pad = ContactSample {
        link: "index_distal",
        point: [0.36, 0.06, -0.013],
        normal: [0.0, 0.0, -1.0],
        force: 2.0,
        sensed: true,
        taxel: Some(412),
        other: "table",
    };
    let bare = ContactSample {
        link: "index_distal",
        point: [0.35, 0.06, 0.013],
        normal: [0.0, 0.0, 1.0],
        force: f64::NAN,
        sensed: false,
        taxel: None,
        other: "box/body",
    };
    let both = [on_pad, bare];
    rec.operator(&OperatorEvent {
        t: 0.0,
        action: "place",
        object: "box",
    })
    .unwrap();
    // Nothing touching: nothing written.
    rec.contacts(0.0, || [].iter().copied(), 0).unwrap();
    rec.contacts(0.005, || both.iter().copied(), 3).unwrap();
    // Contact ends: one empty list, then nothing until the next contact.
    for k in 2..5 {
        rec.contacts(k as f64 * 0.005, || [].iter().copied(), 0)
            .unwrap();
    }
    rec.operator(&OperatorEvent {
        t: 0.02,
        action: "press",
        object: "little.tip",
    })
    .unwrap();
    rec.finish().unwrap();
    let r = Record::read(&path).unwrap();
    assert_eq!(r.undecoded, 0);
    assert_eq!(r.contacts.len(), 2);
    let c = &r.contacts[0];
    assert_eq!((c.t, c.dropped, c.contacts.len()), (0.005, 3, 2));
    assert_eq!(c.contacts[0].taxel, Some(412));
    assert!(c.contacts[0].sensed && !c.contacts[1].sensed);
    assert_eq!(c.contacts[1].taxel, None);
    assert!(c.contacts[1].force.is_nan(), "NaN is written as null");
    assert_eq!(c.contacts[1].other, "box/body");
    assert_eq!(c.contacts[0].point, [0.36, 0.06, -0.013]);
    assert!(r.contacts[1].contacts.is_empty());
    let ops: Vec<(f64, &str, &str)> = r
        .operator
        .iter()
        .map(|o| (o.t, o.action.as_str(), o.object.as_str()))
        .collect();
    assert_eq!(ops, [(0.0, "place", "box"), (0.02, "press", "little.tip")]);
    for topic in [schema::CONTACTS, schema::OPERATOR] {
        let ch = r.channel(topic).unwrap();
        assert_eq!(ch.message_encoding, "json");
        assert!(ch.schema.contains("\"required\""), "{}", ch.schema);
    }
}
