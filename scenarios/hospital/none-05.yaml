format: mllm-search.scenario/1
id: hospital-none-05
title: The consent form for the surgeon's pre-operative check
environment: hospital
schedule_type: none
start_time: "09:10"
time_limit_min: 45
robot_start: {region: patient_rooms_east}
query: >-
  Find the cardiothoracic surgeon Dr. Rebecca Stone, a woman in teal scrubs with a surgical cap
  and magnifying loupes, and hand her the signed consent form before her bypass operation.
target:
  name: Dr. Rebecca Stone
  appearance: {role: surgeon, clothing: teal scrubs, accessories: [surgical cap, loupes]}
  itinerary:
    - {region: doctors_offices, from: "08:30", to: "08:55", activity: reviewing the angiogram, near: desk}
    - {region: recovery_ward, from: "09:00", to: "09:25", activity: pre-operative check with the patient in bay 4, near: curtain}
    - {region: operating_room, from: "09:30", to: "13:00", activity: coronary bypass, near: anesthesia machine}
database:
  - "Operating Room booking 09:30-13:00: coronary bypass, surgeon Dr. Rebecca Stone, patient Mr. Frank Doyle."
  - "Pre-op checklist: the surgeon sees the patient in the pre-op bay of the Recovery Ward (bay 4) 30 minutes before the operation and confirms consent."
  - "Recovery Ward 08:45: Mr. Frank Doyle arrived in bay 4 for pre-op preparation."
  - "Patient Rooms (East): bed 1 free from 12:00."
distractors:
  - name: Dr. Felix Baumann
    appearance: {role: surgeon, clothing: teal scrubs, accessories: [surgical cap]}
    itinerary:
      - {region: operating_room, from: "08:30", to: "10:00", activity: assisting with the setup, near: medical cart}
  - name: Mr. Frank Doyle
    appearance: {role: patient, clothing: surgical gown, accessories: [wristband, blue hair cap]}
    itinerary:
      - {region: recovery_ward, from: "08:45", to: "09:25", activity: pre-op preparation, near: curtain}
      - {region: operating_room, from: "09:30", to: "13:00", activity: surgery, near: stretcher}
  - name: Dr. Samuel Reed
    appearance: {role: anesthetist, clothing: teal scrubs, accessories: [surgical cap, face mask]}
    itinerary:
      - {region: recovery_ward, from: "09:00", to: "09:20", activity: anesthesia assessment, near: trolley}
      - {region: operating_room, from: "09:25", to: "13:05", activity: anesthesia, near: anesthesia machine}
rationale: >-
  No schedule. The booking and the pre-op checklist say the surgeon sees the patient in the
  Recovery Ward pre-op bay 30 minutes before the 09:30 operation, and the patient is there since
  08:45: at 09:10 the Recovery Ward is most likely, the Operating Room next (where she goes at
  09:25), the Doctors' Offices third. Dr. Baumann is a look-alike surgeon without loupes; the
  anesthetist in the same scrubs and cap is with her in the pre-op bay until 09:20.
