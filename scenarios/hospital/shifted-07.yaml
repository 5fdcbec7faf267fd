format: mllm-search.scenario/1
id: hospital-shifted-07
title: A system outage makes Dr. Petrov's clinic run late
environment: hospital
schedule_type: shifted
start_time: "12:05"
time_limit_min: 45
robot_start: {region: icu}
query: >-
  Find Dr. Nikolai Petrov, a doctor in a white coat with a stethoscope and a bow tie, and hand
  him the ICU referral for tomorrow.
target:
  name: Dr. Nikolai Petrov
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, bow tie]}
  itinerary:
    - {region: exam_rooms, from: "09:00", to: "12:25", activity: outpatient clinic running late, near: bed}
    - {region: doctors_offices, from: "12:30", to: "13:00", activity: paperwork, near: desk}
    - {region: staff_lounge, from: "13:05", to: "13:45", activity: lunch, near: sofa}
user_schedule:
  - "09:00-11:30 outpatient clinic in the Exam Rooms"
  - "11:30-12:30 paperwork in the Doctors' Offices (west office)"
  - "12:30-13:15 lunch in the Staff Lounge"
database:
  - "Exam Rooms 10:40: the records system outage delayed Dr. Nikolai Petrov's clinic by about 50 minutes; his last patient is now expected 12:10-12:25."
  - "Doctors' Offices east office: Dr. Helen Brooks, 11:00-13:00."
  - "IT 10:55: the records system is back online."
  - "ICU: visiting hours 14:00-20:00."
distractors:
  - name: Dr. Helen Brooks
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: doctors_offices, from: "11:00", to: "13:00", activity: paperwork in the east office, near: desk}
  - name: Nurse Ines Duarte
    appearance: {role: nurse, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: exam_rooms, from: "08:30", to: "12:40", activity: assisting the clinic, near: monitor}
  - name: Mr. Oskar Lind
    appearance: {role: patient, clothing: grey tracksuit, accessories: [walking frame]}
    itinerary:
      - {region: main_lobby, from: "11:40", to: "12:15", activity: waiting for the last appointment, near: chair}
      - {region: exam_rooms, from: "12:18", to: "12:35", activity: appointment, near: bed}
rationale: >-
  The schedule puts Dr. Petrov in the Doctors' Offices at 12:05, but the outage note says his
  clinic runs about 50 minutes late, with the last patient until 12:25, so he is still in the
  Exam Rooms; afterwards he goes to the offices as scheduled. Dr. Brooks in the east office is a
  look-alike without the bow tie.
