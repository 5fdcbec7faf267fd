format: mllm-search.scenario/1
id: hospital-partial-05
title: Following the phlebotomist's morning blood-draw round
environment: hospital
schedule_type: partial
start_time: "08:50"
time_limit_min: 45
robot_start: {region: doctors_offices}
query: >-
  Find the phlebotomist Ravi Kumar, a man in maroon scrubs with blue gloves and a sample tray,
  and add the urgent blood test request for Patient Ward bed 2 to his round.
target:
  name: Ravi Kumar
  appearance: {role: phlebotomist, clothing: maroon scrubs, accessories: [blue gloves, sample tray]}
  itinerary:
    - {region: icu, from: "07:00", to: "07:55", activity: ICU sample collection, near: bed}
    - {region: patient_rooms_east, from: "08:00", to: "08:35", activity: blood draws, near: bed}
    - {region: patient_rooms_west, from: "08:40", to: "09:15", activity: blood draws, near: bed}
    - {region: patient_ward, from: "09:20", to: "09:55", activity: blood draws, near: bed}
    - {region: exam_rooms, from: "10:00", to: "11:30", activity: outpatient blood draws, near: bed}
user_schedule:
  - "07:00-08:00 sample collection in the ICU"
  - "10:00-11:30 outpatient blood draws in the Exam Rooms"
database:
  - "Phlebotomy round order today, about 35 minutes per area: ICU 07:00, Patient Rooms (East) 08:00, Patient Rooms (West) 08:40, Patient Ward 09:20."
  - "Phlebotomist Asha Menon: Recovery Ward and Patient Rooms (East) pre-op samples 08:30-09:30."
  - "Patient Ward bed 2: fasting blood sample due 09:30."
  - "Doctors' Offices: printer toner replaced."
distractors:
  - name: Asha Menon
    appearance: {role: phlebotomist, clothing: maroon scrubs, accessories: [blue gloves]}
    itinerary:
      - {region: recovery_ward, from: "08:30", to: "08:58", activity: pre-op samples, near: curtain}
      - {region: patient_rooms_east, from: "09:03", to: "09:30", activity: pre-op samples, near: bed}
  - name: Mr. Harold Jensen
    appearance: {role: patient, clothing: hospital gown, accessories: [wristband, walking cane]}
    itinerary:
      - {region: patient_rooms_west, from: "07:30", to: "10:00", activity: resting in bed 2, near: bed}
  - name: Nurse Tom Becker
    appearance: {role: nurse, clothing: blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: patient_rooms_west, from: "08:00", to: "09:00", activity: medication round, near: medical cart}
      - {region: patient_ward, from: "09:05", to: "10:00", activity: ward work, near: monitor}
rationale: >-
  The schedule has a 2 h gap (08:00-10:00) that contains 08:50. The round order puts Ravi Kumar in
  Patient Rooms (West) from 08:40 (about 35 minutes), then the Patient Ward from 09:20, which is
  where he goes next. Asha Menon is a look-alike phlebotomist without a sample tray.
