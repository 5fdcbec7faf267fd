format: mllm-search.scenario/1
id: hospital-shifted-02
title: Complications keep Dr. Weber in the Operating Room past his lunch
environment: hospital
schedule_type: shifted
start_time: "12:30"
time_limit_min: 45
robot_start: {region: patient_rooms_east}
query: >-
  Find the surgeon Dr. Lukas Weber, in green scrubs with a surgical cap and glasses, and bring
  him the pathology report he asked for.
target:
  name: Dr. Lukas Weber
  appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap, glasses]}
  itinerary:
    - {region: operating_room, from: "08:00", to: "13:30", activity: laparoscopic surgery with complications, near: stretcher}
    - {region: staff_lounge, from: "13:35", to: "14:05", activity: late lunch, near: sofa}
    - {region: recovery_ward, from: "14:10", to: "15:30", activity: post-op rounds, near: curtain}
user_schedule:
  - "08:00-11:30 laparoscopic surgery in the Operating Room"
  - "11:45-12:30 lunch in the Staff Lounge"
  - "12:30-14:00 post-op rounds in the Recovery Ward"
database:
  - "11:20 Operating Room: complications during the laparoscopic surgery (bleeding); Dr. Lukas Weber expects to close around 13:30."
  - "Recovery Ward 11:40: Dr. Weber's post-op round moved to 14:00; Dr. Felix Baumann covers urgent questions."
  - "Staff Lounge: lunch buffet cleared at 13:00."
  - "Patient Rooms (East): new mattress delivery at 15:00."
distractors:
  - name: Dr. Felix Baumann
    appearance: {role: surgeon, clothing: green scrubs, accessories: [surgical cap]}
    itinerary:
      - {region: recovery_ward, from: "11:40", to: "14:00", activity: covering the ward, near: curtain}
  - name: Dr. Amara Obi
    appearance: {role: anesthetist, clothing: blue scrubs, accessories: [surgical cap, glasses]}
    itinerary:
      - {region: operating_room, from: "07:45", to: "13:40", activity: anesthesia, near: anesthesia machine}
  - name: Nurse Lea Park
    appearance: {role: nurse, clothing: blue scrubs}
    itinerary:
      - {region: staff_lounge, from: "12:15", to: "12:55", activity: lunch, near: table}
rationale: >-
  The schedule says post-op rounds in the Recovery Ward at 12:30, but the 11:20 note says
  complications keep Dr. Weber operating until about 13:30 and the round was moved to 14:00, so
  he is still in the Operating Room. Dr. Baumann in the Recovery Ward is a look-alike without
  glasses.
