format: mllm-search.scenario/1
id: hospital-none-01
title: Emergency drugs for the doctor attending a deteriorating ICU patient
environment: hospital
schedule_type: none
start_time: "11:30"
time_limit_min: 45
robot_start: {region: main_lobby}
query: >-
  Deliver this box of adrenaline syringes to Dr. Isabel Reyes, the emergency physician in blue
  scrubs with a stethoscope and a yellow badge reel; she is dealing with an emergency right now.
target:
  name: Dr. Isabel Reyes
  appearance: {role: doctor, clothing: blue scrubs, accessories: [stethoscope, yellow badge reel]}
  itinerary:
    - {region: exam_rooms, from: "10:30", to: "11:10", activity: urgent assessments, near: bed}
    - {region: icu, from: "11:15", to: "12:40", activity: treating the deteriorating patient in bed 3, near: bed}
database:
  - "11:12 rapid response call: patient in ICU bed 3 deteriorating; emergency physician on call responding."
  - "On-call rota today: emergency physician Dr. Isabel Reyes (pager 214), 08:00-20:00."
  - "Operating Room: no surgeries before 13:00 (maintenance)."
  - "Exam Rooms: outpatient clinic Dr. Kaito Ito 09:00-12:00."
  - "Main Lobby: lost and found moved behind the nurses' station."
distractors:
  - name: Dr. Kaito Ito
    appearance: {role: doctor, clothing: white coat, accessories: [stethoscope]}
    itinerary:
      - {region: exam_rooms, from: "09:00", to: "12:00", activity: outpatient clinic, near: bed}
  - name: Dr. Lena Vogt
    appearance: {role: doctor, clothing: blue scrubs, accessories: [stethoscope]}
    itinerary:
      - {region: icu, from: "11:00", to: "13:00", activity: ICU doctor at bed 1, near: monitor}
  - name: Nurse Grace Lin
    appearance: {role: nurse, clothing: light blue scrubs, accessories: [face mask]}
    itinerary:
      - {region: icu, from: "07:00", to: "15:00", activity: ICU charge nurse, near: bed}
rationale: >-
  No schedule. The query says she is handling an emergency; the 11:12 rapid response call in the
  ICU and the on-call rota naming her as the emergency physician make the ICU the most likely
  place, with the Exam Rooms (urgent assessments) and the Operating Room (closed until 13:00)
  as the other candidates. Dr. Vogt in the ICU is a look-alike (blue scrubs and stethoscope,
  no yellow badge reel).
