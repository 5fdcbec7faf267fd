format: mllm-search.scenario/1
id: hospital-partial-09
title: Nurse Haddad escorting a patient transfer to the ICU
environment: hospital
schedule_type: partial
start_time: "09:35"
time_limit_min: 45
robot_start: {region: exam_rooms}
query: >-
  Find Nurse Amal Haddad, a nurse in navy scrubs with a hijab and a stethoscope, and give her
  the transfer file of the patient she is taking care of.
target:
  name: Nurse Amal Haddad
  appearance: {role: nurse, clothing: navy scrubs, accessories: [hijab, stethoscope]}
  itinerary:
    - {region: patient_ward, from: "07:00", to: "09:05", activity: medication round, near: medical cart}
    - {region: icu, from: "09:12", to: "09:50", activity: handover of the transferred patient at bed 1, near: bed}
    - {region: main_lobby, from: "09:58", to: "12:00", activity: admissions, near: reception desk}
user_schedule:
  - "07:00-09:00 morning medication round in the Patient Ward"
  - "10:00-12:00 admissions at the nurses' station in the Main Lobby"
database:
  - "Bed management 09:05: patient Ivan Petrenko transferred from the Patient Ward to the ICU, bed 1, escorted by Nurse Amal Haddad; a bedside handover usually takes 30-40 minutes."
  - "ICU: Nurse Grace Lin is charge nurse today."
  - "Exam Rooms: blood pressure monitor in the east room under repair."
distractors:
  - name: Nurse Sara Lund
    appearance: {role: nurse, clothing: navy scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU nurse, near: monitor}
  - name: Nurse Joan Pike
    appearance: {role: nurse, clothing: blue scrubs, accessories: [glasses]}
    itinerary:
      - {region: patient_ward, from: "07:00", to: "15:00", activity: ward nurse, near: bed}
  - name: Receptionist Dana Quinn
    appearance: {role: receptionist, clothing: grey cardigan, accessories: [headset]}
    itinerary:
      - {region: main_lobby, from: "07:00", to: "12:00", activity: front desk, near: reception desk}
rationale: >-
  The schedule has a 1 h gap (09:00-10:00). Bed management says she escorted a transfer to ICU
  bed 1 at 09:05 and the handover takes 30-40 minutes, so at 09:35 she is in the ICU; at 09:50
  she walks to the Main Lobby for admissions (the next entry). Sara Lund in the ICU is a
  look-alike nurse without the hijab. The robot starts far away, in the Exam Rooms.
