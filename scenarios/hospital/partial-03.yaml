format: mllm-search.scenario/1
id: hospital-partial-03
title: Dr. Lindqvist's coffee between clinic and the evening ICU round
environment: hospital
schedule_type: partial
start_time: "15:15"
time_limit_min: 45
robot_start: {region: recovery_ward}
query: >-
  Find Dr. Marcus Lindqvist, a doctor in a white coat with a stethoscope, and ask him to sign
  the discharge summary; he said he would grab a coffee and a piece of the birthday cake after
  his clinic.
target:
  name: Dr. Marcus Lindqvist
  appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
  itinerary:
    - {region: exam_rooms, from: "13:00", to: "14:58", activity: outpatient clinic, near: bed}
    - {region: staff_lounge, from: "15:05", to: "15:50", activity: coffee break, near: armchair}
    - {region: icu, from: "15:58", to: "18:00", activity: evening round, near: bed}
user_schedule:
  - "13:00-15:00 outpatient clinic in the Exam Rooms"
  - "16:00-18:00 evening round in the ICU"
database:
  - "Staff Lounge 15:00: birthday cake for Nurse Ana Costa, all staff welcome."
  - "Exam Rooms: Dr. Lindqvist's clinic finished on time at 15:00."
  - "Doctors' Offices: both offices booked 15:00-16:00 for medical student exams (do not disturb)."
  - "ICU charge nurse: Dr. Lindqvist expected at 16:00 for the evening round."
distractors:
  - name: Dr. Omar Haddad
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope, glasses]}
    itinerary:
      - {region: staff_lounge, from: "15:00", to: "15:40", activity: birthday cake, near: kitchen counter}
      - {region: exam_rooms, from: "15:45", to: "17:00", activity: clinic}
  - name: Nurse Ana Costa
    appearance: {role: nurse, clothing: pink scrubs, accessories: [party hat]}
    itinerary:
      - {region: staff_lounge, from: "14:55", to: "15:45", activity: her birthday cake, near: table}
  - name: Cleaner Mehmet Aydin
    appearance: {role: cleaner, clothing: grey uniform, accessories: [yellow gloves]}
    itinerary:
      - {region: recovery_ward, from: "14:30", to: "16:00", activity: cleaning, near: trolley}
rationale: >-
  The schedule has a 1 h gap (15:00-16:00). The query's coffee and birthday cake plus the 15:00
  cake in the Staff Lounge point to the lounge, and the offices are booked for exams. At 15:50 he
  leaves for the ICU round, the next schedule entry. Dr. Haddad in the lounge is a look-alike
  (also wears glasses). The robot starts close by in the Recovery Ward.
