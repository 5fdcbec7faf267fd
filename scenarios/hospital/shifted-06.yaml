format: mllm-search.scenario/1
id: hospital-shifted-06
title: A sick call sends Nurse Mendes to the Recovery Ward instead of training
environment: hospital
schedule_type: shifted
start_time: "13:20"
time_limit_min: 45
robot_start: {region: exam_rooms}
query: >-
  Find Nurse Carlos Mendes, a nurse in dark blue scrubs with glasses and a clipboard, and give
  him the updated bed list for this afternoon.
target:
  name: Nurse Carlos Mendes
  appearance: {role: nurse, clothing: dark blue scrubs, accessories: [glasses, clipboard]}
  itinerary:
    - {region: staff_lounge, from: "12:30", to: "12:55", activity: lunch, near: table}
    - {region: recovery_ward, from: "13:00", to: "15:00", activity: covering the Recovery Ward, near: curtain}
    - {region: patient_rooms_west, from: "15:05", to: "19:00", activity: afternoon shift, near: medical cart}
user_schedule:
  - "12:30-13:00 lunch in the Staff Lounge"
  - "13:00-14:30 infection control training in the Staff Lounge"
  - "14:30-19:00 afternoon shift in Patient Rooms (West)"
database:
  - "Staffing 12:50: the Recovery Ward nurse called in sick; Nurse Carlos Mendes covers the Recovery Ward 13:00-15:00 and will miss the training."
  - "Staff Lounge 13:00-14:30: infection control training goes ahead with six attendees (trainer Nurse Ruth Adler)."
  - "Patient Rooms (West): afternoon shift starts at 15:00 today instead of 14:30."
  - "IT: password reset for the bed management system on Thursday."
distractors:
  - name: Nurse Ruth Adler
    appearance: {role: nurse, clothing: dark blue scrubs, accessories: [clipboard]}
    itinerary:
      - {region: staff_lounge, from: "12:50", to: "14:40", activity: running the training, near: tv}
  - name: Nurse Kofi Boateng
    appearance: {role: nurse, clothing: dark blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: staff_lounge, from: "12:55", to: "14:30", activity: attending the training, near: armchair}
  - name: Mr. Ivan Sokolov
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband, oxygen mask]}
    itinerary:
      - {region: recovery_ward, from: "11:00", to: "16:00", activity: recovering after surgery, near: curtain}
rationale: >-
  The schedule says training in the Staff Lounge at 13:20, but the 12:50 staffing entry sends
  Nurse Mendes to cover the Recovery Ward 13:00-15:00. Two look-alike nurses in dark blue scrubs
  (one with a clipboard, one with glasses) are at the training in the lounge.
