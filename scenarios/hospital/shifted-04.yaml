format: mllm-search.scenario/1
id: hospital-shifted-04
title: Mrs. Larsen's X-ray brought forward into a free slot
environment: hospital
schedule_type: shifted
start_time: "09:50"
time_limit_min: 45
robot_start: {region: elevator_lobby}
query: >-
  Find the patient Ingrid Larsen, an elderly woman in a hospital gown with a wristband and an
  arm sling, and tell her that her son has arrived and will wait by her bed.
target:
  name: Ingrid Larsen
  appearance: {role: patient, clothing: hospital gown, accessories: [wristband, arm sling]}
  itinerary:
    - {region: patient_rooms_east, from: "07:00", to: "09:36", activity: resting in bed 1, near: bed}
    - {region: operating_room, from: "09:42", to: "10:15", activity: X-ray of the left arm, near: x-ray machine}
    - {region: patient_rooms_east, from: "10:22", to: "12:00", activity: resting in bed 1, near: bed}
user_schedule:
  - "07:00-11:00 resting in Patient Rooms (East), bed 1 (breakfast 08:00, visitors from 10:00)"
  - "11:00-11:30 X-ray of the left arm in the X-ray room next to the Operating Room"
  - "11:30-12:30 lunch and rest in Patient Rooms (East)"
database:
  - "Radiology 09:35: Ingrid Larsen's X-ray brought forward from 11:00 to 09:40 because a slot became free; the porter took her to the X-ray room next to the Operating Room."
  - "Radiology: an X-ray with positioning and waiting takes about 30 minutes; patients are then brought back to their room."
  - "Visitor log 09:45: Mr. Erik Larsen, son of Ingrid Larsen, signed in for Patient Rooms (East)."
  - "Operating Room theatre: no surgery before 13:00 today."
distractors:
  - name: Mrs. Dora Fenn
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband]}
    itinerary:
      - {region: patient_rooms_east, from: "07:00", to: "12:00", activity: resting in bed, near: curtain}
  - name: Radiographer Yusuf Demir
    appearance: {role: radiographer, clothing: maroon scrubs, accessories: [lead apron]}
    itinerary:
      - {region: operating_room, from: "08:00", to: "12:00", activity: X-ray sessions, near: x-ray machine}
  - name: Mr. Erik Larsen
    appearance: {role: visitor, clothing: black jacket, accessories: [flowers]}
    itinerary:
      - {region: elevator_lobby, from: "09:40", to: "09:52", activity: arriving}
      - {region: patient_rooms_east, from: "09:57", to: "11:00", activity: waiting by his mother's bed, near: bed}
rationale: >-
  The schedule puts Mrs. Larsen in her bed in Patient Rooms (East) until 11:00, but radiology
  brought her X-ray forward to 09:40, so at 09:50 she is in the X-ray room (the Operating Room
  region); about 10:15 she is brought back to bed 1. Dora Fenn in Patient Rooms (East) is a
  look-alike patient without the sling.
